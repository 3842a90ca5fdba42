# SPDX-License-Identifier: GPL-3.0-or-later
"""The independent checks' frequency-domain pieces in plain Python (no code
shared with the C library), from `ridecomfort linearize` output: complex
Gaussian elimination, the saddle FRFs and the paper's road PSD. Used by
check_analyze.py and check_simulate.py."""
import math


def solve(A, b):
    """x of A x = b by Gaussian elimination with partial pivoting (complex)."""
    n = len(A)
    M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(M[r][c]))
        M[c], M[piv] = M[piv], M[c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            for k in range(c, n + 1):
                M[r][k] -= f * M[c][k]
    x = [0j] * n
    for r in range(n - 1, -1, -1):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x


def frf(lin, f):
    """Saddle x and z accelerations per unit front and rear road input at f Hz
    (0 at f = 0: an acceleration FRF), from linearize's M, C, K, K_road, C_road
    and output rows."""
    if f == 0:
        return {"saddle_x": (0j, 0j), "saddle_z": (0j, 0j)}
    w = 2 * math.pi * f
    n = len(lin["M"])
    Z = [[lin["K"][i][j] - w * w * lin["M"][i][j] + 1j * w * lin["C"][i][j] for j in range(n)] for i in range(n)]
    rows = {o["name"]: o["row"] for o in lin["outputs"]}
    q = [solve(Z, [lin["K_road"][i][k] + 1j * w * lin["C_road"][i][k] for i in range(n)]) for k in range(2)]
    return {name: tuple(-w * w * sum(rows[name][i] * q[k][i] for i in range(n)) for k in range(2))
            for name in ("saddle_x", "saddle_z")}


def road_psd(f, V, S0=64e-6, n0=1 / (2 * math.pi), n1=2.0, n2=1.5):
    """Paper eq. 19 read per Hz (conventions.md, Road): G(n) per cycle/m at
    n = f / V, divided by V; by default the average road of Table 2."""
    if f <= 0:
        return 0.0
    n = f / V
    return S0 * (n / n0) ** (-(n1 if n <= n0 else n2)) / V
