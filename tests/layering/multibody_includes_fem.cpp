// Must not compile: the engine sees core/, modes/ and multibody/ only (the
// include views of CMakeLists.txt). tests/CMakeLists.txt builds it and expects
// the compiler to report fem/mesh.hpp as not found.
#include "fem/mesh.hpp"
#include "multibody/system.hpp"
