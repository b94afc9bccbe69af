// Where an installed OSM's data is — see data_dir.hpp.
#include "behaviors/data_dir.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "engine/base/errors.hpp"

namespace osm::behaviors {
namespace {

namespace fs = std::filesystem;

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "behaviors", ec) && fs::is_directory(dir / "sim" / "models", ec);
}

}  // namespace

std::string data_dir() {
  const char* set = std::getenv("OSM_DATA_DIR");
  if (set != nullptr && *set != '\0') return set;
  // This library is PREFIX/lib/libosm_data.so or PREFIX/lib/<triplet>/libosm_data.so.
  std::string tried;
  Dl_info self{};
  std::error_code ec;
  if (::dladdr(reinterpret_cast<void*>(&data_dir), &self) != 0 && self.dli_fname != nullptr) {
    fs::path up = fs::canonical(self.dli_fname, ec).parent_path();
    for (int level = 0; !ec && level < 3 && !up.empty(); ++level, up = up.parent_path()) {
      if (holds_data(up / "share" / "osm")) return (up / "share" / "osm").string();
      tried += (up / "share" / "osm").string() + ", ";
    }
  }
  if (holds_data(OSM_INSTALLED_DATA_DIR)) return OSM_INSTALLED_DATA_DIR;
  throw RuntimeError("no OSM data (behaviors/ and sim/models/) in " + tried +
                     OSM_INSTALLED_DATA_DIR
                     " (where it was installed), and OSM_DATA_DIR is not set");
}

}  // namespace osm::behaviors
