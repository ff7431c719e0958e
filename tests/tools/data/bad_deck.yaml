# genmodes must refuse the deck's CELAS1 by name and line, writing nothing.
body: bad_deck
units: SI
mesh: bad_deck.bdf
interfaces:
  - {name: root, node: 1, role: inboard}
mode_sets:
  - {name: free, modes: 2}
