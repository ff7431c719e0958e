// Must not compile: the engine sits below the scene layer and cannot see
// scene/ (its include view holds core/, modes/ and multibody/ only).
// tests/CMakeLists.txt builds it and expects scene/scene.hpp not to be found.
#include "multibody/system.hpp"
#include "scene/scene.hpp"
