"""`claims-diff`: two builds' verdicts side by side, flips first, with what differs between them;
a build of the earlier verdict policy read as it is, its verdicts marked."""

from __future__ import annotations

import json
import shutil

from conftest import swm_cli

from swm.results import verdicts

EARLIER_NAME = {new: old for old, new in verdicts.EARLIER.items()}  # a verdict as the earlier policy named it


def copy_build(src, dest):
    for name in ("data", "results", "tables"):
        shutil.copytree(src / name, dest / name)
    return dest


def test_a_build_against_itself_differs_in_nothing(smoke_project):
    claims = smoke_project / "results/claims.json"
    out = swm_cli(smoke_project, "claims-diff", str(claims), str(claims)).stdout
    assert "\n0 verdicts differ:" in out and "\n0 claims keep their verdict with other numbers:" in out
    assert "package versions: none" in out and "code: none" in out and "config: none" in out


def test_a_flip_comes_first_with_its_differing_inputs_and_the_versions_that_moved(smoke_project, tmp_path):
    other = copy_build(smoke_project, tmp_path / "other")
    found = json.loads((other / "results/claims.json").read_text())
    flipped = next(c for c in found["claims"] if c["verdict"] == verdicts.REPRODUCED)
    flipped["verdict"] = verdicts.NOT_REPRODUCED
    (other / "results/claims.json").write_text(json.dumps(found))
    lineage = json.loads((other / "tables/claims.tex.lineage.json").read_text())["numbers"]
    read = next(r["file"] for name, e in lineage.items() if name.startswith(f"{flipped['id']} |") for r in e["reads"])
    metric = json.loads((other / read).read_text())
    metric["edited"] = True  # another number in one of the files the claim read
    metric["provenance"]["environment"] = {**metric["provenance"]["environment"], "numpy": "0.0.1"}
    (other / read).write_text(json.dumps(metric))

    out = swm_cli(smoke_project, "claims-diff", "results/claims.json", str(other / "results/claims.json")).stdout
    flips = out.split("\n1 verdicts differ:\n")[1].split("\n\n")[0]
    assert flips.startswith(f"  {flipped['id']} ") and "verdict: reproduced -> not reproduced" in flips
    assert f"metric files differ, e.g. {read}" in flips
    assert "package versions: numpy " in out and " -> 0.0.1 (in 1 artifacts)" in out
    machine = json.loads(
        swm_cli(
            smoke_project, "claims-diff", "results/claims.json", str(other / "results/claims.json"), "--json"
        ).stdout
    )
    assert [r["id"] for r in machine["claims"] if r["verdict"][0] != r["verdict"][1]] == [flipped["id"]]


def hand_made(root, verdicts: dict[str, str], earlier: bool = False):
    """A build's results/claims.json alone (no tables, nothing upstream): the claims of ``verdicts``,
    named as the earlier policy named them where ``earlier``."""
    claims = [
        {"id": cid, "claim": f"claim {cid}", "ours": "1.0", "verdict": EARLIER_NAME.get(v, v) if earlier else v}
        for cid, v in verdicts.items()
    ]
    path = root / "results/claims.json"
    path.parent.mkdir(parents=True)
    record = {"kind": "claims", "claims": claims, "provenance": {"inputs": {}, "config": {"seeds": [0, 1, 2]}}}
    if not earlier:  # a build of this policy has the correction; one of the earlier has none
        record["correction"] = {"method": "Benjamini-Hochberg", "alpha": 0.05, "decisive": 3}
    path.write_text(json.dumps(record))
    return path


def test_a_build_of_the_earlier_policy_is_read_its_verdicts_marked_as_that_policys(tmp_path):
    new = {
        "C01": verdicts.REPRODUCED,
        "C02": verdicts.DIRECTION,
        "C03": verdicts.NOT_REPRODUCED,
        "C04": verdicts.NOT_RUN,
    }
    old = {**new, "C02": verdicts.UNDECIDED}  # C02: inconclusive then, reproduced in direction only now
    a = hand_made(tmp_path / "old", old, earlier=True)
    b = hand_made(tmp_path / "new", new)
    assert "holds" in a.read_text() and "inconclusive" in a.read_text()  # the earlier policy's names

    out = swm_cli(tmp_path, "claims-diff", str(a), str(b)).stdout
    assert (
        "(1 does not hold (earlier policy), 1 holds (earlier policy), 1 inconclusive (earlier policy), 1 not run)"
        in out
    )
    assert "A was judged under the earlier verdict policy, B under the current one" in out
    flips = out.split("\n3 verdicts differ:\n")[1].split("\n\n")[0]
    shown = [line.strip() for line in flips.splitlines() if line.strip().startswith("verdict:")]
    assert shown == [
        "verdict: holds (earlier policy) -> reproduced",
        "verdict: inconclusive (earlier policy) -> reproduced in direction only",
        "verdict: does not hold (earlier policy) -> not reproduced",
    ]
    assert "\n1 claims the same in both." in out  # not run: the one verdict both policies name alike

    machine = json.loads(swm_cli(tmp_path, "claims-diff", str(a), str(b), "--json").stdout)
    assert machine["policy"] == ["earlier", "current"]
    assert {r["id"]: r["verdict"] for r in machine["claims"]}["C01"] == ["holds", "reproduced"]  # as each file has it
    same = json.loads(swm_cli(tmp_path, "claims-diff", str(b), str(b), "--json").stdout)
    assert same["policy"] == ["current", "current"]
