extends: ../twodof.yaml
name: bad variant
suspension:
  front:
    damping: -5
    stroke: fast
