#include "multibody/workspace.hpp"

namespace fmbd::multibody {

Workspace::Workspace(const System& sys)
    : frames(sys.bodies.size()), J(sys.bodies.size()), Jdot_u(sys.bodies.size()), x(sys.bodies.size()) {
  M.setZero(sys.nv(), sys.nv());
  f.setZero(sys.nv());
  q_dot.setZero(sys.nq());
}

}  // namespace fmbd::multibody
