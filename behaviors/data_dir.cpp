// Where an installed OSM's data is — see data_dir.hpp.
#include "behaviors/data_dir.hpp"

#include <cstdlib>

namespace osm::behaviors {

std::string data_dir() {
  const char* set = std::getenv("OSM_DATA_DIR");
  return set != nullptr && *set != '\0' ? set : OSM_INSTALLED_DATA_DIR;
}

}  // namespace osm::behaviors
