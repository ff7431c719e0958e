// The control case of multibody_includes_fem.cpp: what the engine may include
// (its own headers, the modal file, core) compiles with the same settings.
#include "core/so3.hpp"
#include "modes/modal_file.hpp"
#include "multibody/system.hpp"
