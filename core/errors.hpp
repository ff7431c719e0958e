#pragma once
// The error vocabulary of every library: InputError, NumericalError,
// InternalError, msg() and FMBD_CHECK. The definitions still live in
// fem/check.hpp (header-only, no dependency); core code includes this header
// so that moving them here later is a change of this file and a forwarding
// fem/check.hpp, not of the users.
#include "fem/check.hpp"
