// Where `osm` finds its data — see data.hpp.
#include "tools/cli/data.hpp"

#include <filesystem>
#include <system_error>

namespace osm::cli {

const std::string& data_dir() {
  static const std::string dir = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path installed = exe.parent_path().parent_path() / "share" / "osm";
    if (!ec && fs::is_directory(installed / "behaviors", ec)) return installed.string();
    return std::string(OSM_SOURCE_DIR);
  }();
  return dir;
}

std::string behaviors_dir() { return data_dir() + "/behaviors"; }
std::string models_dir() { return data_dir() + "/sim/models"; }
std::string model_path() { return models_dir() + "/trisk.urdf"; }

}  // namespace osm::cli
