build:
  commit: 60f5ad974d7384e698deda65007c15bae8769a0d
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
    ours: 'N=3: 3.42 [2.05, 5.72]×; N=5: 4.92 [2.45, 9.89]×; N=8: 7.82 [4.04, 15.1]×'
    verdict: holds
  C02:
    ours: 'N=3: 11.1×; N=5: 9.82×; N=8: 8.57×'
    verdict: holds
  C03:
    ours: 'N=5: 0.0398 vs 0.0583, difference -0.0185 [-0.0419, 0.00494]; N=8: 0.0548 vs 0.0569, difference -0.00211 [-0.0157,
      0.0115]'
    verdict: holds
  C04:
    ours: 'N=5: 0.17 vs 0.253, difference -0.0836 [-0.178, 0.011]; N=8: 0.264 vs 0.286, difference -0.0227 [-0.0897, 0.0442]'
    verdict: holds
  C05:
    ours: 'N=3: 0.852 [0.722, 0.983]; N=5: 0.826 [0.736, 0.915]; N=8: 0.779 [0.701, 0.858]'
    verdict: holds
  C06:
    ours: 'N=3: 0.95 [0.888, 1.01]; N=5: 0.91 [0.852, 0.969]; N=8: 0.904 [0.839, 0.968]'
    verdict: holds
  C07:
    ours: 'N=3: 1; N=5: 1; N=8: 1'
    verdict: holds
  C08:
    ours: 100 [98.3, 102]
    verdict: holds
  C09:
    ours: 'N=3: 0.615 vs 1.12, p = 0.026, below at 3 of 3 seeds; N=5: 0.32 vs 1.22, p = 0.0008, below at 3 of 3 seeds; N=8:
      0.295 vs 1.25, p = 0.0014, below at 3 of 3 seeds'
    verdict: holds
  C10:
    ours: 'N=3: 0.297 vs 0.615, p = 0.08, below at 3 of 3 seeds; N=5: 0.228 vs 0.32, p = 0.0021, below at 3 of 3 seeds; N=8:
      0.14 vs 0.295, p = 0.047, below at 3 of 3 seeds'
    verdict: inconclusive
  C11:
    ours: 0.4 [0.185, 0.615], p = 0.062
    verdict: holds
  C12:
    ours: 0/20 [0, 0.168] vs 3/20, p = 0.23
    verdict: holds
  C13:
    ours: 7/20 [0.154, 0.592] vs 3/20, p = 0.27
    verdict: holds
  C14:
    ours: 24/60 vs 0/20, p = 0.000278 within layouts (per seed 0.00098, 0.0078, 0.0078)
    verdict: does not hold
  C15:
    ours: 0.0167 vs 0.4, p = 0.012, below at 3 of 3 seeds
    verdict: holds
  C16:
    ours: 'N=3: 6,916; N=5: 8,452; N=8: 10,756'
    verdict: does not hold
  C17:
    ours: 'N=3: 5,892; N=5: 5,892; N=8: 5,892'
    verdict: holds
  C18:
    ours: 6.0e-04 vs 0.224, p = 0.012
    verdict: holds
  C19:
    ours: 'N=5: 0.0595 vs 0.0717, p = 0.03; N=8: 0.0411 vs 0.0448, p = 0.089'
    verdict: inconclusive
  C20:
    ours: 6.0e-04 [-0.00497, 0.00618]
    verdict: holds
  C21:
    ours: '3.82 → 1.09 over 3--8, p = 0; N=3: 3.82×; N=5: 2.01×; N=8: 1.09×'
    verdict: holds
  C22:
    ours: 'N=3: 3.82 [1.86, 7.84]×; N=5: 8.33 [1.99, 34.9]×; N=8: 6.71 [2.07, 21.8]×'
    verdict: holds
  C23:
    ours: 'N=3: 0.526 vs 0.908, p = 0.015; N=5: 0.374 vs 0.854, p = 0.0067; N=8: 0.331 vs 0.787, p = 0.0031'
    verdict: holds
  C24:
    ours: 'N=3: 0.0434 %; N=5: 0.201 %; N=8: 0.0279 %'
    verdict: does not hold
  C25:
    ours: 'N=3: 36.6 [-56.3, 129] %; N=5: 39.4 [29.2, 49.6] %; N=8: 52.5 [47, 57.9] %'
    verdict: holds
  C26:
    ours: 'N=3: 0.101 vs 0.202, p = 0.1; N=5: 0.0821 vs 0.166, p = 0.0074; N=8: 0.0957 vs 0.154, p = 0.035'
    verdict: inconclusive
  C27:
    ours: 'N=3: 1.58 vs 1.2, p = 0.8; N=5: 1.65 vs 2.06, p = 0.21; N=8: 2.1 vs 1.75, p = 0.81; N=3: 2 vs 1.2, p = 0.79; N=5:
      2.02 vs 2.06, p = 0.4; N=8: 1.61 vs 1.75, p = 0.31; N=3: 1.2 [0.981, 1.48]×; N=5: 2.06 [0.857, 4.96]×; N=8: 1.75 [0.981,
      3.11]×'
    verdict: does not hold
  C29:
    ours: 'N=3: 0.0839 vs 0.096, p = 0.031; N=5: 0.0398 vs 0.0583, p = 0.038; N=8: 0.0548 vs 0.0569, p = 0.29'
    verdict: inconclusive
  C30:
    ours: 'N=3: 0.096 vs 0.101, p = 0.18; N=5: 0.0583 vs 0.0821, p = 0.0085; N=8: 0.0569 vs 0.0957, p = 0.0013'
    verdict: inconclusive
  C31:
    ours: 'N=3: 0.526 vs 0.526, difference 0; N=5: 0.374 vs 0.374, difference 0; N=8: 0.331 vs 0.331, difference 0'
    verdict: holds
  C32:
    ours: 0.224 → 0.115 → 0.0316 → 6.0e-04 over 0--3, p = 0.15
    verdict: inconclusive
  C33:
    ours: 'N=3: 0.37 → 0.37 over 0.001--0.01, p = 0.72; N=5: 0.241 → 0.24 over 0.001--0.01, p = 0.95; N=8: 0.184 → 0.183 over
      0.001--0.01, p = 0.82'
    verdict: does not hold
  C34:
    ours: 'N=3: 0.994 [0.98, 1.01]; N=5: 0.993 [0.984, 1]; N=8: 0.995 [0.989, 1]'
    verdict: does not hold
  C35:
    ours: 'N=3: 0.54 vs 0.852, p = 0.0074; N=5: 0.388 vs 0.826, p = 0.0027; N=8: 0.311 vs 0.779, p = 0.00098'
    verdict: holds
  C36:
    ours: 'N=3: 0.234 vs 0.234, difference -5.1e-04 [-0.0241, 0.0231]; N=5: 0.17 vs 0.174, difference -0.0048 [-0.0126, 0.00304];
      N=8: 0.264 vs 0.279, difference -0.015 [-0.0308, 7.4e-04]'
    verdict: holds
  C37:
    ours: 'N=3: 1.83 [0.781, 4.28]×; N=5: 3.8 [3.54, 4.07]×; N=8: 4.24 [2.1, 8.57]×'
    verdict: holds
  C38:
    ours: 'N=3: 0.615 vs 0.297, difference 0.318 [-0.309, 0.946]; N=5: 0.32 vs 0.228, difference 0.0922 [0.0665, 0.118]; N=8:
      0.295 vs 0.14, difference 0.154 [-0.0653, 0.374]'
    verdict: does not hold
  C39:
    ours: 'N=3: 1.16 vs 0.639, difference 0.523 [-0.593, 1.64]; N=5: 0.824 vs 0.605, difference 0.219 [0.178, 0.259]; N=8:
      1.01 vs 0.543, difference 0.471 [-0.0732, 1.01]'
    verdict: does not hold
  C40:
    ours: 'N=3: 0.141 [-0.0811, 0.364]; N=5: 0.0158 [-0.00164, 0.0332]; N=8: 0.0441 [-0.063, 0.151]'
    verdict: holds
  C41:
    ours: 'N=3: 0.281 → 1.12 over 1--20, p = 0.0013; N=5: 0.273 → 1.22 over 1--20, p = 0.0013; N=8: 0.299 → 1.25 over 1--20,
      p = 6.1e-05'
    verdict: holds
  C42:
    ours: 0.837 vs 0.835, difference 0.0015 [-0.0136, 0.0166]
    verdict: holds
  C43:
    ours: '0'
    verdict: holds
  C44:
    ours: 86 [80, 92.5]
    verdict: holds
  C45:
    ours: 0.526 vs 0.586, p = 0.11; 0.526 vs 0.781, p = 0.019; 0.526 vs 0.829, p = 0.0087; 0.526 vs 0.908, p = 0.015; 0.526
      → 0.526 over 0.1--1, change 0
    verdict: inconclusive
  C46:
    ours: 0.526 vs 0.586, p = 0.11
    verdict: inconclusive
  C47:
    ours: 20/20 [0.832, 1] vs 10/10, p = 1
    verdict: holds
  C48:
    ours: 9.35 [8.04, 10.7] over episodes
    verdict: holds
  C49:
    ours: 20/20 [0.832, 1] vs 19/20, p = 1
    verdict: holds
  C50:
    ours: 1/20 [0.00127, 0.249] vs 0/20, p = 1
    verdict: holds
  C51:
    ours: 1/20 [0.00127, 0.249] vs 0/20, p = 1
    verdict: holds
  C52:
    ours: 0.0333 vs 0, p = 0.91
    verdict: inconclusive
  C53:
    ours: 0.367 [0.0798, 0.654]
    verdict: holds
  C54:
    ours: 2.12 [0.987, 4.54]
    verdict: holds
  C55:
    ours: 1/20 [0.00127, 0.249] vs 0/20, p = 1
    verdict: holds
  C56:
    ours: 0.125 [0.0262, 0.224], p = 0.054
    verdict: holds
  C57:
    ours: 0.28 [0.242, 0.319] over episodes
    verdict: holds
  C58:
    ours: 0.263 [0.22, 0.305], p = 0.044
    verdict: does not hold
  C59:
    ours: 24/60 vs 1/60, p = 1e-07 within layouts (per seed 1.9e-06, 0.00038, 0.00038)
    verdict: holds
  C60:
    ours: 24/60 vs 20/20, p = 2.15e-06 within layouts (per seed 0.00098, 0.00012, 0.00012)
    verdict: holds
  C61:
    ours: 'N=3: 6,916; N=5: 8,452; N=8: 10,756'
    verdict: holds
  C62:
    ours: 'N=3: 76,809; N=5: 82,959; N=8: 92,184'
    verdict: holds
  C63:
    ours: 'N=3: 39,936; N=5: 81,920; N=8: 167,936'
    verdict: holds
  C64:
    ours: 0.934 → 0.992 over 0--1, p = 0.059
    verdict: inconclusive
  C65:
    ours: 0.866 → 0.768 over 0--1, p = 0.0081
    verdict: holds
  C66:
    ours: 0.0851 vs 0.0836, difference 0.00157 [-0.00368, 0.00682]
    verdict: holds
  C67:
    ours: 'N=3: 0.0839 vs 0.321, p = 0.0022; N=5: 0.0398 vs 0.332, p = 0.0032; N=8: 0.0548 vs 0.368, p = 0.0034'
    verdict: holds
  C68:
    ours: 'N=3: 0.234 vs 0.234, p = 0.47; N=5: 0.17 vs 0.174, p = 0.06; N=8: 0.264 vs 0.279, p = 0.027'
    verdict: inconclusive
  C69:
    ours: 0 vs 0.4, p = 0.0076
    verdict: holds
  C70:
    ours: 19/60 vs 3/20, p = 0.126 within layouts (per seed 0.25, 0.25, 0.14)
    verdict: holds
  C71:
    ours: 'N=3: 2.44 [1.81, 3.28]×; N=5: 3.19 [1.83, 5.57]×; N=8: 4.56 [2.36, 8.79]×'
    verdict: holds
  C72:
    ours: 'N=3: 0.234 vs 0.269, difference -0.0348 [-0.0664, -0.0033]; N=5: 0.17 vs 0.253, difference -0.0836 [-0.178, 0.011];
      N=8: 0.264 vs 0.286, difference -0.0227 [-0.0897, 0.0442]'
    verdict: holds
  C73:
    ours: 'N=3: significant at 2 of 20 horizons (largest p 0.15); N=5: significant at 17 of 20 horizons (largest p 0.082);
      N=8: significant at 20 of 20 horizons (largest p 0.047)'
    verdict: inconclusive
  C74:
    ours: 'N=3: 0.319 → 0.202 → 0.101 → 0.0839 over 0--3, p = 0.11; N=5: 0.274 → 0.166 → 0.0821 → 0.0398 over 0--3, p = 0.012;
      N=8: 0.324 → 0.154 → 0.0957 → 0.0548 over 0--3, p = 0.035'
    verdict: inconclusive
  C75:
    ours: 'N=3: 0.321 vs 0.319, difference 0.00195 [-0.108, 0.112]; N=5: 0.332 vs 0.274, difference 0.0586 [-0.00591, 0.123];
      N=8: 0.368 vs 0.324, difference 0.0437 [0.0231, 0.0643]'
    verdict: holds
  C76:
    ours: 0.899 vs 0.866, difference 0.0328 [0.00404, 0.0615]
    verdict: holds
  C77:
    ours: 'N=3: 0.54 vs 0.54, p = 0.21; N=5: 0.388 vs 0.388, p = 1; N=8: 0.31 vs 0.311, p = 0.041'
    verdict: inconclusive
  C78:
    ours: --
    verdict: not run
  C79:
    ours: --
    verdict: not run
  C80:
    ours: --
    verdict: not run
how: the paper build (snakemake -c2 tables/claims.tex) of a fresh clone of this commit with mujoco, mujoco-core, mujoco-studio
  and mujoco-studio-wasm 4.1.0 installed over the lock (pip install --no-deps), on this project's 2-core machine beside a
  test run
kind: claims-reference
made: '2026-12-22'
