sections:
  - type: figure
    figure: sweep
  - type: figure
    figure: frf
    set: [suspension.rear.damping=700:2100:15]
  - type: figure
    figure: sweep
    set:
      - suspension.rear.damping=700:2100
      - suspension.front.damping
      - tyres.rear.radial_stiffness=9e4,9e4
  - type: figure
    figure: sweep
    set: ["a=1,2", "b=1,2", "c=1,2", "d=1,2"]
  - type: figure
    figure: sweep
    set: [suspension.rear.damping=700:2100:200, suspension.front.damping=400:1000:60]
