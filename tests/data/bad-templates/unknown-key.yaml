sections:
  - type: indices
    captoin: hello
