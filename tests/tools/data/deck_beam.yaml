# Tiny cantilever from a NASTRAN deck (deck_beam.bdf) for the genmodes smoke
# test: the deck brings the model, the spec the interfaces and mode sets.
body: deck_beam
units: SI
mesh: deck_beam.bdf
interfaces:
  - {name: root, node: 1, role: inboard, joint: {type: fixed}}
  - {name: tip, node: 5, role: outboard}
mode_sets:
  - {name: clamped, spc: "1", modes: 4}
