#pragma once
// PETSc objects destroyed with their owner (KSP, EPS, Vec, VecScatter).
#include <petscksp.h>

namespace fmbd::fem::detail {

template <class Obj, PetscErrorCode (*Destroy)(Obj*)>
class Owned {
 public:
  Owned() = default;
  ~Owned() {
    if (obj_) Destroy(&obj_);
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  Obj* out() { return &obj_; }
  Obj get() const { return obj_; }

 private:
  Obj obj_ = nullptr;
};
using OwnedKsp = Owned<KSP, KSPDestroy>;
using OwnedVec = Owned<Vec, VecDestroy>;
using OwnedScatter = Owned<VecScatter, VecScatterDestroy>;

}  // namespace fmbd::fem::detail
