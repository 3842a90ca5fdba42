# The prototype behind the indexed-path fit test (tests/rig/check_rig.py):
# tests/data/progressive-rear.yaml with its third spring-curve point and the
# swingarm pivot height moved. Only rig_synth and the final comparison read
# this file; `fit` sees the synthetic UFF file and progressive-rear.yaml.
extends: ../progressive-rear.yaml
name: progressive rear, perturbed (rig test prototype)
geometry:
  swingarm_pivot: [0.2501, 0.3638]   # m (progressive-rear: [0.2501, 0.3406]; height +6.8 %, x as there: fit varies only the height)
suspension:
  rear:
    curve: [[0, 141], [0.04, 800], [0.08, 1930]]   # N (progressive-rear: 1700 at 0.08 m, +13.5 %)
