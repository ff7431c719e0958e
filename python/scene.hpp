#pragma once
// fmbd.Scene as held by the bindings: the parsed scene with its overrides
// applied (python/scene.cpp), shared with fmbd.Simulator (python/simulator.cpp).
#include <memory>

#include "scene/output.hpp"
#include "scene/scene.hpp"
#include "python/bindings.hpp"

namespace fmbd::python {

struct PyScene {
  multibody::Scene scene;
};

/// The signals of a history as {name: read-only view [nt, k]} kept alive by `owner`.
py::dict history_signals(const multibody::TimeHistory& h, py::handle owner);

}  // namespace fmbd::python
