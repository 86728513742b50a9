#!/usr/bin/env bash
# Set up everything the pipeline and its tests need: a virtualenv with the pinned
# packages in .venv, and a LaTeX engine (the tests compile the generated tables).
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v pdflatex >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        apt-get update -qq && apt-get install -y -qq --no-install-recommends \
            texlive-latex-base texlive-latex-recommended >/dev/null
    else
        echo "install.sh: pdflatex not found; install TeX Live (texlive-latex-recommended)" >&2
        exit 1
    fi
fi
[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e '.[test]'
