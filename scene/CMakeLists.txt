# scene: the layer above the engine. A scene file (YAML) is parsed, then
# resolved against its modal files, into the engine's SystemSpec with a source
# map (scene.hpp); overrides, runs, recorded signals, the step-wise driver,
# views of a run, and the outboard inertia that genmodes augments with. The
# engine (multibody/) cannot include scene/: its include view does not hold it
# (tests/layering/multibody_includes_scene.cpp). Namespace fmbd::multibody:
# the scene layer speaks the engine's vocabulary (System, BodySpec, ...).
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_scene ${SCENE_SOURCES})
fmbd_include_view(fmbd_scene PUBLIC scene)
target_link_libraries(fmbd_scene PUBLIC fmbd_multibody fmbd_modal yaml-cpp nlohmann_json::nlohmann_json)
