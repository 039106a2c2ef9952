// A sluice gate as triangles: its upstream and downstream faces (the section
// less the opening) and the opening's sides and lintel. The faces follow the
// same ring polygon as the lining, so they meet it without gaps.
#pragma once

#include "components/sim_world/centreline.h"
#include "components/sim_world/mesh_writer.h"
#include "components/sim_world/section_profile.h"
#include "components/sim_world/world.h"

namespace flisp::sim {

void add_gate_mesh(const Gate& gate, const Centreline& centreline, const SectionProfile& profile,
                   const SectionProfile::Ring& ring, MeshWriter* writer);

}  // namespace flisp::sim
