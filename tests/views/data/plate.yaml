# A small steel plate of quadrilaterals and triangles, its x = 0 edge tied to a
# root node by a rigid link (tests/views/test_views.py: shells and rigid-link
# dependents in the view files).
body: plate
units: SI
mesh: plate.geo
materials:
  steel: {E: 2.0e11, nu: 0.3, density: 7800.0}
sets:
  plate: {material: steel, shell: {thickness: 0.01}}
rigid_links:
  - {name: root clamp, reference: root, nodes: edge}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: free}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - name: free
    modes: 4
