# The paper's average road given explicitly: S0 in m^3 = m^2/(cycle/m) at
# n0 (default 1/(2 pi) cycle/m), slopes 2 and 1.5.
name: explicit road
speed: {distribution: uniform}
road: {S0: 64.0e-6, n1: 2, n2: 1.5}
