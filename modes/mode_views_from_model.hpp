#pragma once
// The mode views of a computed set from its FE model (modes/mode_views.hpp
// for the file and what each cell and field means).
#include "fem/model.hpp"
#include "modes/mode_views.hpp"

namespace fmbd::modes {

/// The mesh and shapes of a computed set: `Phi` [6 NN, NM] over every FE DOF
/// (ModeSetResult::Phi), `data` the set's modal data (names, frequencies and
/// the inboard node, whose id locates q).
ModeViews make_mode_views(const fem::Model& model, const MatrixXd& Phi, const ModalData& data);

}  // namespace fmbd::modes
