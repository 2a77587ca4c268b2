#include "core/bidir/path_storage.h"
#include <memory>

namespace lp {
namespace bidir {

PathStorage& threadPathStorage() {
  thread_local std::unique_ptr<PathStorage> storage = std::make_unique<PathStorage>();
  return *storage;
}

}  // namespace bidir
}  // namespace lp
