# A study named "histories" (its table is histories.csv), for mbsweep's
# output-onto-input test (tests/tools/CMakeLists.txt): the rigid pendulum, its
# own integrator, compared with itself.
scene: ../../../meshes/scenes/pendulum.yaml
t_end: 0.1
repeats: 1
signals: [pivot.q]
