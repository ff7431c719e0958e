#pragma once
// The diagonal of an FE model's lumped mass matrix, node by node, for MBDyn's
// record group 11 (modes/mbdyn_export.hpp).
#include "fem/model.hpp"
#include "modes/mbdyn_export.hpp"

namespace fmbd::modes {

/// Assembles each element's lumped mass (fem::MassFormulation::Lumped: half a
/// beam's mass and section inertia at each end, the shells' own lumping) and
/// the concentrated masses as they are, and keeps the diagonal of every node's
/// 6x6 block, in the model's node order. Augmentations are not part of the
/// model and are not included: group 11 is the body alone, as group 12.
NodalLumpedMass nodal_lumped_mass(const fem::Model& model);

}  // namespace fmbd::modes
