// Joining the processes of a distributed render (docs/distributed.md). With MPI compiled in
// (LIGHTPATH_MPI) and an MPI launcher around the process, the group is every rank of
// MPI_COMM_WORLD; otherwise it is the process alone (soloGroup()), and the renderer runs the
// same loop as the group of one.
#pragma once
#include "core/render/render_group.h"
#include <memory>
#include <string>

namespace lp::app {

class Membership {
 public:
  explicit Membership(std::unique_ptr<RenderGroup> group = nullptr) : owned_(std::move(group)) {}
  RenderGroup& group() { return owned_ ? *owned_ : soloGroup(); }

 private:
  std::unique_ptr<RenderGroup> owned_;  // ends the MPI session when it goes
};

// Returns the group, or throws std::runtime_error when the process cannot join one (built
// without MPI but started as one of several ranks: each would render and write the whole image).
Membership joinRenderGroup();

}  // namespace lp::app
