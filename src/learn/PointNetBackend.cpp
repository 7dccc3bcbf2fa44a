#include "learn/PointNetBackend.h"

#include "mesh/Errors.h"
#include "util/ShippedFiles.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

namespace plush {

std::string pointNetModulePath() {
  const char* chosen = std::getenv("PLUSH_LEARN_MODULE");
  return chosen && *chosen ? chosen : shippedFile("lib/plushlab/libplushlearn.so", PLUSH_LEARN_MODULE);
}

const PointNetBackend& pointNetBackend() {
  static std::once_flag once;
  static const PointNetBackend* backend = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    const std::string path = pointNetModulePath();
    // Never closed: the networks made by it may live until the program ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      failure = "the point network's module " + path + " could not be opened (" + dlerror() +
                "); set PLUSH_LEARN_MODULE to the path of libplushlearn.so";
      return;
    }
    using Entry = const PointNetBackend* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, PLUSH_POINTNET_BACKEND_SYMBOL));
    if (!entry) {
      failure = "the point network's module " + path + " has no entry " PLUSH_POINTNET_BACKEND_SYMBOL;
      return;
    }
    const PointNetBackend* table = entry();
    if (!table || table->version != kPointNetBackendVersion) {
      failure = "the point network's module " + path + " is of another version of PlushLab (" +
                std::to_string(table ? table->version : 0) + ", " + std::to_string(kPointNetBackendVersion) +
                " needed)";
      return;
    }
    backend = table;
  });
  if (!backend) throw SolverFailure(failure);
  return *backend;
}

}  // namespace plush
