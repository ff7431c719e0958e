#pragma once
// The component's finite-element model from its spec: the gmsh route
// (fem::read_mesh + fem::build_model with the spec's recipe) or an imported
// NASTRAN / Abaqus deck (fem/fe_deck.hpp) with the spec's own masses and rigid
// links added. Every tool that needs a component's model calls this.
#include "fem/model.hpp"
#include "modes/component_spec.hpp"

namespace fmbd::modes {

/// Builds the model. For a deck, also checks the spec against it: each
/// interface node exists (a deck node id, or a deck node set of one node), and
/// when the deck has ASET/ASET1 grids the interfaces are exactly those grids;
/// each mode set's `spc` names a constraint set of the deck. Abaqus names are
/// upper case in the model (as Abaqus makes them): the spec writes them so.
/// Throws InputError naming the spec file and line, or the deck.
fem::Model build_component_model(const ComponentSpec& spec);

}  // namespace fmbd::modes
