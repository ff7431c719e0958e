#pragma once
// The error vocabulary moved to core/errors.hpp (the validation layer that
// every library shares); this header forwards so that existing code compiles.
#include "core/errors.hpp"
