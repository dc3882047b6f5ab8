#include "version.hpp"

#include <hdf5.h>
#include <nlopt.h>

#include <Eigen/Core>
#include <ctime>
#include <sstream>

namespace formation {

std::string version_string() {
  std::string v = FORMATION_VERSION;
  const std::string commit = FORMATION_GIT_COMMIT;
  if (!commit.empty()) v += " (git " + commit + ")";
  return v;
}

std::string dependency_versions() {
  int nlopt_major = 0, nlopt_minor = 0, nlopt_bugfix = 0;
  nlopt_version(&nlopt_major, &nlopt_minor, &nlopt_bugfix);
  unsigned h5_major = 0, h5_minor = 0, h5_release = 0;
  H5get_libversion(&h5_major, &h5_minor, &h5_release);
  std::ostringstream s;
  s << "Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
    << "; NLopt " << nlopt_major << "." << nlopt_minor << "." << nlopt_bugfix << "; yaml-cpp "
    << FORMATION_YAML_CPP_VERSION << "; HDF5 " << h5_major << "." << h5_minor << "." << h5_release;
  return s.str();
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

RunMetadata run_metadata(const LoadedScenario& loaded, std::uint64_t seed,
                         const std::string& command_line) {
  RunMetadata metadata;
  metadata.scenario_name = loaded.scenario.name;
  metadata.scenario_yaml = loaded.scenario_yaml;
  metadata.resolved_yaml = loaded.resolved_yaml;
  metadata.version = version_string();
  metadata.dependencies = dependency_versions();
  metadata.created_utc = utc_now_iso8601();
  metadata.seed = seed;
  metadata.dt_s = loaded.scenario.dt_s;
  metadata.command_line = command_line;
  metadata.included_files = loaded.included_texts;
  return metadata;
}

}  // namespace formation
