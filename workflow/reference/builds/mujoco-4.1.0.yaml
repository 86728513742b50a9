build:
  commit: 070e76f5d054c5e23ff9b6dbbea03f41f09e2a83
  dirty: false
  versions:
    matplotlib: 3.11.2
    mujoco: 4.1.0
    numpy: 2.4.6
    pandas: 3.1.2
    pyarrow: 26.0.1
    python: 3.11.7
    scipy: 1.17.1
    torch: 2.13.0+cpu
claims:
  C01:
    ours: 'N=3: 3.42 [2.09, 5.6]× against 2.55 (2.04--3.19); N=5: 4.92 [2.52, 9.61]× against 3.16 (2.53--3.95); N=8: 7.82
      [4.15, 14.7]× against 4.63 (3.71--5.79)'
    verdict: undecided
  C02:
    ours: 'N=3: 11.1× against 11.1 (8.55--11.2); N=5: 9.82× against 9.82 (8.55--11.2); N=8: 8.57× against 8.57 (8.55--11.2)'
    verdict: reproduced
  C03:
    ours: 'N=5: 0.0595 vs 0.0717, difference -0.0122 [-0.0306, 0.00618] against -0.003 (-0.0244--0.0184); N=8: 0.0411 vs 0.0448,
      difference -0.00373 [-0.0145, 0.007] against 0 (-0.0162--0.0162)'
    verdict: undecided
  C04:
    ours: 'N=5: 0.238 vs 0.296, difference -0.0585 [-0.133, 0.0158] against -0.02 (-0.109--0.0692); N=8: 0.213 vs 0.242, difference
      -0.0288 [-0.0819, 0.0244] against -0.004 (-0.098--0.09)'
    verdict: undecided
  C05:
    ours: 'N=3: 0.852 [0.663, 0.944] against 0.867 (0.694--1.08); N=5: 0.826 [0.726, 0.894] against 0.802 (0.642--1); N=8:
      0.779 [0.696, 0.845] against 0.829 (0.663--1.04)'
    verdict: undecided
  C06:
    ours: 'N=3: 0.95 [0.795, 0.989] against (0.736--1.21); N=5: 0.91 [0.838, 0.952] against (0.736--1.21); N=8: 0.904 [0.813,
      0.953] against (0.736--1.21)'
    verdict: reproduced
  C07:
    ours: 'N=3: 1 against 1 (0.8--1.25); N=5: 1 against 1 (0.8--1.25); N=8: 1 against 1 (0.8--1.25)'
    verdict: reproduced
  C08:
    ours: 99.7 [98.3, 101] against 99.4 (79.5--124)
    verdict: reproduced
  C09:
    ours: 'N=3: 0.615 vs 1.12, gap 0.509 [0.156, 0.862], one-sided p = 0.026, below at 3 of 3 seeds; N=5: 0.32 vs 1.22, gap
      0.895 [0.791, 1], one-sided p = 0.0008, below at 3 of 3 seeds; N=8: 0.295 vs 1.25, gap 0.955 [0.809, 1.1], one-sided
      p = 0.0014, below at 3 of 3 seeds'
    verdict: reproduced
  C10:
    ours: 'N=3: 0.297 vs 0.615, gap 0.318 [-0.107, 0.744], one-sided p = 0.08, below at 3 of 3 seeds; N=5: 0.228 vs 0.32,
      gap 0.0922 [0.0747, 0.11], one-sided p = 0.0021, below at 3 of 3 seeds; N=8: 0.14 vs 0.295, gap 0.154 [0.00528, 0.303],
      one-sided p = 0.047, below at 3 of 3 seeds'
    verdict: undecided
  C11:
    ours: 0.4 [0.253, 0.568] against 0.23 (0.184--0.287)
    verdict: undecided
  C12:
    ours: '0/60 against 3/20: 0 [0, 0.0984] against (0.12--0.187)'
    verdict: not reproduced
  C13:
    ours: '7/20 against 3/20: 0.35 [0.123, 0.554] against (0.12--0.187)'
    verdict: undecided
  C14:
    ours: 0.4 vs 0, difference 0.4 [0.193, 0.607] against 0.08 (0.05--0.11)
    verdict: not reproduced
  C15:
    ours: 0.0167 vs 0.4, gap 0.383 [0.208, 0.559], one-sided p = 0.012, below at 3 of 3 seeds
    verdict: reproduced
  C16:
    ours: 'N=3: 6,916; N=5: 8,452; N=8: 10,756'
    verdict: not reproduced
  C17:
    ours: 'N=3: 5,892; N=5: 5,892; N=8: 5,892'
    verdict: reproduced
  C18:
    ours: 0.00201 vs 0.205, gap 0.203 [0.142, 0.263], one-sided p = 0.0051
    verdict: reproduced
  C19:
    ours: 'N=5: 0.0595 vs 0.0717, gap 0.0122 [0.00303, 0.0214], one-sided p = 0.03; N=8: 0.0411 vs 0.0448, gap 0.00373 [-0.0016,
      0.00906], one-sided p = 0.089'
    verdict: undecided
  C20:
    ours: 0.00201 [9.3e-05, 0.0433] against 0.001 (8.0e-04--0.00125)
    verdict: undecided
  C21:
    ours: '3.82 → 1.09 over 3--8, one-sided p = 0; N=3: 3.82× against 3.82 (1.05--3.85); N=5: 2.01× against 2.01 (1.05--3.85);
      N=8: 1.09× against 1.09 (1.05--3.85)'
    verdict: reproduced
  C22:
    ours: 'N=3: 3.73 [2.12, 6.55]× against 3.13 (2.5--3.91); N=5: 5.63 [1.84, 17.3]× against 3.49 (2.79--4.36); N=8: 8.96
      [3.56, 22.5]× against 5.12 (4.1--6.4)'
    verdict: undecided
  C23:
    ours: 'N=3: 0.54 vs 0.852, gap 0.312 [0.199, 0.425], one-sided p = 0.0075; N=5: 0.388 vs 0.826, gap 0.437 [0.343, 0.532],
      one-sided p = 0.0027; N=8: 0.31 vs 0.779, gap 0.469 [0.408, 0.529], one-sided p = 0.00097'
    verdict: reproduced
  C24:
    ours: 'N=3: 0.0434 % against (0--0.045); N=5: 0.201 % against (0--0.045); N=8: 0.0279 % against (0--0.045)'
    verdict: not reproduced
  C25:
    ours: 'N=3: 18.7 [-54.1, 91.4] % against 34.9 (27.9--43.6); N=5: 42.2 [34.2, 50.2] % against 39 (31.2--48.7); N=8: 51.4
      [47.2, 55.7] % against 47.2 (37.7--59)'
    verdict: undecided
  C26:
    ours: 'N=3: 0.108 vs 0.249, gap 0.141 [0.0485, 0.234], one-sided p = 0.024; N=5: 0.095 vs 0.169, gap 0.0742 [0.0569, 0.0916],
      one-sided p = 0.0032; N=8: 0.0815 vs 0.156, gap 0.0746 [0.047, 0.102], one-sided p = 0.0078'
    verdict: reproduced
  C27:
    ours: 'N=3: 1.23 vs 1.21, gap -0.0223 [-0.628, 0.584], one-sided p = 1; N=5: 1.73 vs 1.6, gap -0.135 [-0.839, 0.568],
      one-sided p = 1; N=8: 2.06 vs 1.98, gap -0.0765 [-0.612, 0.459], one-sided p = 1; N=3: 2.31 vs 1.21, gap -1.1 [-2.42,
      0.227], one-sided p = 1; N=5: 1.78 vs 1.6, gap -0.186 [-0.443, 0.0704], one-sided p = 1, below half the paper''s gap
      (0.51); N=8: 1.92 vs 1.98, gap 0.068 [-0.329, 0.465], one-sided p = 0.33; N=3: 1.21 [1.03, 1.42]× against 1.91 (1.52--2.38);
      N=5: 1.6 [0.802, 3.17]× against 1.64 (1.32--2.06); N=8: 1.98 [1.26, 3.12]× against 1.96 (1.57--2.45)'
    verdict: undecided
  C29:
    ours: 'N=3: 0.0895 vs 0.098, gap 0.00847 [0.00313, 0.0138], one-sided p = 0.022; N=5: 0.0595 vs 0.0717, gap 0.0122 [0.00303,
      0.0214], one-sided p = 0.03; N=8: 0.0411 vs 0.0448, gap 0.00373 [-0.0016, 0.00906], one-sided p = 0.089'
    verdict: undecided
  C30:
    ours: 'N=3: 0.098 vs 0.108, gap 0.0101 [0.00274, 0.0174], one-sided p = 0.028; N=5: 0.0717 vs 0.095, gap 0.0232 [0.0179,
      0.0285], one-sided p = 0.003; N=8: 0.0448 vs 0.0815, gap 0.0367 [0.0334, 0.04], one-sided p = 0.00047'
    verdict: reproduced
  C31:
    ours: 'N=3: 0.54 vs 0.54, difference 0 against 0 (-0.108--0.108); N=5: 0.388 vs 0.388, difference 0 against 0 (-0.0776--0.0776);
      N=8: 0.31 vs 0.31, difference 0 against 0 (-0.0588--0.0588)'
    verdict: reproduced
  C32:
    ours: 0.205 → 0.158 → 0.0329 → 0.00201 over 0--3
    verdict: undecided
  C33:
    ours: 'N=3: 0.37 → 0.37 over 0.001--0.01, one-sided p = 1; N=5: 0.241 → 0.24 over 0.001--0.01, one-sided p = 1; N=8: 0.184
      → 0.183 over 0.001--0.01, one-sided p = 1'
    verdict: undecided
  C34:
    ours: 'N=3: 0.994 [0.981, 1] against (0--0.625); N=5: 0.993 [0.979, 0.998] against (0--0.625); N=8: 0.995 [0.985, 0.998]
      against (0--0.625)'
    verdict: not reproduced
  C35:
    ours: 'N=3: 0.54 vs 0.852, gap 0.312 [0.2, 0.424], one-sided p = 0.0074; N=5: 0.388 vs 0.826, gap 0.437 [0.343, 0.532],
      one-sided p = 0.0027; N=8: 0.311 vs 0.779, gap 0.469 [0.408, 0.529], one-sided p = 0.00098'
    verdict: reproduced
  C36:
    ours: 'N=3: 0.237 vs 0.241, difference -0.00319 [-0.0217, 0.0154] against -0.002 (-0.0648--0.0608); N=5: 0.238 vs 0.241,
      difference -0.00373 [-0.00988, 0.00242] against -0.006 (-0.0924--0.0804); N=8: 0.213 vs 0.225, difference -0.0122 [-0.0245,
      2.1e-04] against -0.008 (-0.103--0.0868)'
    verdict: reproduced
  C37:
    ours: 'N=3: 1.83 [0.808, 4.13]× against 3.33 (2.66--4.16); N=5: 3.8 [3.55, 4.06]× against 3.74 (3--4.68); N=8: 4.24 [2.16,
      8.33]× against 6.43 (5.14--8.04)'
    verdict: undecided
  C38:
    ours: 'N=3: 0.615 vs 0.297, difference 0.318 [-0.284, 0.921] against 0 (-0.0554--0.0554); N=5: 0.32 vs 0.228, difference
      0.0922 [0.0675, 0.117] against 0 (-0.036--0.036); N=8: 0.295 vs 0.14, difference 0.154 [-0.0565, 0.365] against 0 (-0.0216--0.0216)'
    verdict: not reproduced
  C39:
    ours: 'N=3: 1.16 vs 0.639, difference 0.523 [-0.548, 1.59] against 0.03 (-0.086--0.146); N=5: 0.824 vs 0.605, difference
      0.219 [0.178, 0.26] against 0.03 (-0.106--0.166); N=8: 1.01 vs 0.543, difference 0.471 [-0.0515, 0.993] against 0.01
      (-0.136--0.156)'
    verdict: undecided
  C40:
    ours: 'N=3: 0.141 [0.0215, 0.931] against 0 (-0.0746--0.0746); N=5: 0.0158 [0.00374, 0.0666] against 0 (-0.0586--0.0586);
      N=8: 0.0441 [0.00388, 0.502] against 0 (-0.0364--0.0364)'
    verdict: undecided
  C41:
    ours: 'N=3: 0.281 → 1.12 over 1--20, one-sided p = 0.0013; N=5: 0.273 → 1.22 over 1--20, one-sided p = 0.0013; N=8: 0.299
      → 1.25 over 1--20, one-sided p = 6.1e-05'
    verdict: reproduced
  C42:
    ours: 0.807 vs 0.81, difference -0.00236 [-0.0143, 0.00954] against -0.005 (-0.171--0.161)
    verdict: reproduced
  C43:
    ours: 0 against 0 (-0.5--0.5)
    verdict: reproduced
  C44:
    ours: 87.6 [82.7, 92.8] against 90 (72--112)
    verdict: reproduced
  C45:
    ours: 0.54 vs 0.615, gap 0.0752 [0.018, 0.132], one-sided p = 0.031; 0.54 vs 0.747, gap 0.207 [0.119, 0.294], one-sided
      p = 0.01; 0.54 vs 0.799, gap 0.259 [0.191, 0.327], one-sided p = 0.004; 0.54 vs 0.852, gap 0.312 [0.199, 0.425], one-sided
      p = 0.0075; 0.54 → 0.54 over 0.1--1, change 0 against 0 (-0.108--0.108)
    verdict: reproduced
  C46:
    ours: 0.54 vs 0.615, gap 0.0752 [0.018, 0.132], one-sided p = 0.031
    verdict: reproduced
  C47:
    ours: '20/20 against 10/10: 1 [0.881, 1] against (0.8--1.25)'
    verdict: reproduced
  C48:
    ours: 9.35 [7.74, 11] against 11 (8.8--13.8)
    verdict: undecided
  C49:
    ours: '20/20 against 19/20: 1 [0.875, 1] against (0.76--1.19)'
    verdict: reproduced
  C50:
    ours: '1/20 against 0/20: 0.05 [0, 0.196] against (-0.0467--0.0467)'
    verdict: undecided
  C51:
    ours: '1/20 against 0/20: 0.05 [0, 0.196] against (-0.0467--0.0467)'
    verdict: undecided
  C52:
    ours: 0.0333 vs 0, gap -0.0333 [-0.082, 0.0153], one-sided p = 1, below half the paper's gap (0.15)
    verdict: not reproduced
  C53:
    ours: 0.367 [0.153, 0.65] against 0.23 (0.184--0.287)
    verdict: undecided
  C54:
    ours: 2.12 [1.02, 4.4] against 2 (1.6--2.5)
    verdict: undecided
  C55:
    ours: '1/20 against 0/20: 0.05 [0, 0.196] against (-0.0467--0.0467)'
    verdict: undecided
  C56:
    ours: 0.125 [0.0761, 0.206] against 0.204 (0.163--0.255)
    verdict: undecided
  C57:
    ours: 0.27 [0.217, 0.336] against 0.281 (0.225--0.351)
    verdict: undecided
  C58:
    ours: 0.263 [0.231, 0.299] against 0.318 (0.254--0.397)
    verdict: undecided
  C59:
    ours: 24/60 vs 1/60, p = 1e-07 within layouts (per seed 0.00098, 0.035, 0.0078)
    verdict: reproduced
  C60:
    ours: 24/60 vs 20/20, p = 2.1e-06 within layouts (per seed 0.00098, 0.00012, 0.00012)
    verdict: reproduced
  C61:
    ours: 'N=3: 6,916 against 6,916 (6,916--6,916); N=5: 8,452 against 8,452 (8,452--8,452); N=8: 10,756 against 10,756 (10,756--10,756)'
    verdict: reproduced
  C62:
    ours: 'N=3: 76,809 against 76,809 (76,808--76,810); N=5: 82,959 against 82,959 (82,958--82,960); N=8: 92,184 against 92,184
      (92,184--92,184)'
    verdict: reproduced
  C63:
    ours: 'N=3: 39,936 against 39,936 (39,936--39,936); N=5: 81,920 against 81,920 (81,920--81,920); N=8: 167,936 against
      167,936 (167,936--167,936)'
    verdict: reproduced
  C64:
    ours: 0.908 → 0.985 over 0--1, one-sided p = 0.013
    verdict: reproduced
  C65:
    ours: 0.804 → 0.693 over 0--1, one-sided p = 0.0021
    verdict: reproduced
  C66:
    ours: 0.091 vs 0.0882, difference 0.0028 [-0.00148, 0.00708] against 0.003 (-0.0256--0.0316)
    verdict: reproduced
  C67:
    ours: 'N=3: 0.0895 vs 0.334, gap 0.244 [0.217, 0.271], one-sided p = 0.00071; N=5: 0.0595 vs 0.335, gap 0.276 [0.236,
      0.316], one-sided p = 0.0012; N=8: 0.0411 vs 0.368, gap 0.327 [0.283, 0.371], one-sided p = 0.0011'
    verdict: reproduced
  C68:
    ours: 'N=3: 0.237 vs 0.241, gap 0.00319 [-0.00607, 0.0124], one-sided p = 0.21; N=5: 0.238 vs 0.241, gap 0.00373 [6.6e-04,
      0.0068], one-sided p = 0.036; N=8: 0.213 vs 0.225, gap 0.0122 [0.00598, 0.0183], one-sided p = 0.015'
    verdict: undecided
  C69:
    ours: 0 vs 0.4, gap 0.4 [0.254, 0.546], one-sided p = 0.0076
    verdict: reproduced
  C70:
    ours: 0.317 vs 0.15, difference 0.167 [0.0968, 0.237] against 0.08 (0.05--0.11)
    verdict: undecided
  C71:
    ours: 'N=3: 2.44 [1.83, 3.24]× against 2.55 (2.04--3.19); N=5: 3.19 [1.87, 5.45]× against 3.16 (2.53--3.95); N=8: 4.56
      [2.43, 8.56]× against 4.63 (3.71--5.79)'
    verdict: undecided
  C72:
    ours: 'N=3: 0.237 vs 0.264, difference -0.0264 [-0.0511, -0.00166] against -0.036 (-0.106--0.0336); N=5: 0.238 vs 0.296,
      difference -0.0585 [-0.133, 0.0157] against -0.02 (-0.109--0.0692); N=8: 0.213 vs 0.242, difference -0.0288 [-0.0813,
      0.0237] against -0.004 (-0.098--0.09)'
    verdict: undecided
  C73:
    ours: 'N=3: significant at 2 of 20 horizons; N=5: significant at 17 of 20 horizons; N=8: significant at 20 of 20 horizons'
    verdict: undecided
  C74:
    ours: 'N=3: 0.306 → 0.249 → 0.108 → 0.0895 over 0--3; N=5: 0.293 → 0.169 → 0.095 → 0.0595 over 0--3; N=8: 0.321 → 0.156
      → 0.0815 → 0.0411 over 0--3'
    verdict: undecided
  C75:
    ours: 'N=3: 0.334 vs 0.306, difference 0.0274 [-0.0588, 0.114] against -0.004 (-0.0774--0.0694); N=5: 0.335 vs 0.293,
      difference 0.0425 [-0.00806, 0.0931] against 0.045 (-0.0186--0.109); N=8: 0.368 vs 0.321, difference 0.0466 [0.0305,
      0.0628] against 0.061 (-0.0098--0.132)'
    verdict: undecided
  C76:
    ours: 0.852 vs 0.812, difference 0.0404 [0.0178, 0.0629] against 0.058 (-0.105--0.221)
    verdict: reproduced
  C77:
    ours: 'N=3: 0.54 vs 0.54, gap 2.8e-04 [-5.4e-04, 0.00111], one-sided p = 0.21; N=5: 0.388 vs 0.388, gap 0, one-sided p
      = 1; N=8: 0.31 vs 0.311, gap 1.7e-04 [1.8e-05, 3.3e-04], one-sided p = 0.041'
    verdict: not reproduced
  C78:
    ours: --
    verdict: not run
  C79:
    ours: 0.157 [0.14, 0.176] against (0.04--0.125)
    verdict: not reproduced
  C80:
    ours: --
    verdict: not run
how: the paper build (3 seeds) with MuJoCo 4.1.0 installed over the lock, judged under the equivalence policy (docs/claims.md)
kind: claims-reference
made: '2026-12-23'
