#pragma once
// <sweep>: a scenario, axes over --set paths, repetitions and a base seed,
// expanded into the list of runs the computational engine hands out. Checking
// the axes against the scenario and the plugins is ves::plugin::checkSweep.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ves/open/document_reader.h"
#include "ves/open/element.h"

namespace ves::open {

struct SweepAxis {
  std::string path;                 // a --set path, e.g. agents.sensor[block].range
  std::vector<std::string> values;  // as text, in order
  std::string where;                // file:line:col of the <axis>
  // Common random numbers: runs that differ only in this axis get the same
  // seeds (e.g. every block kind meets the same placements).
  bool sharedSeeds = false;
};

struct SweepRun {
  std::size_t index = 0;            // position in the expansion; the run's key
  std::vector<std::string> values;  // one per axis
  std::uint64_t repetition = 0;     // 0-based
  std::uint64_t seed = 0;
};

struct Sweep {
  std::string name;
  Element scenario;  // the scenario document, inline (resolve() reads a referenced file)
  std::vector<SweepAxis> axes;
  std::uint64_t repetitions = 1;
  std::uint64_t baseSeed = 1;
  std::string database;
  // Where the scenario's own files (a shape beside it) are found: the folder
  // of the scenario file resolve() read, as an absolute path. Units on other
  // hosts need that folder at the same path (a shared file system). Not part
  // of id(): the same sweep from another folder is the same sweep.
  std::string scenarioDirectory;
  double runTimeoutSeconds = 600;
  // "newest-agent": ranges as the thesis's own sweep driver assigned them. It
  // stepped the range axis for a fixed agent count, then went back to the
  // first range and added one agent, and only that agent got the first range:
  // at the first range value, agents 0..N-2 keep the last one. "" = every
  // agent gets the point's range.
  std::string legacyRange;
  std::string legacyKept;  // the range older agents keep (default: the axis's last value)
  std::size_t countAxis = 0, rangeAxis = 0;  // with legacyRange: which axes those are

  // From a schema-valid <sweep> whose scenario is inline. Throws DocumentError
  // for an empty axis or a missing scenario.
  static Sweep fromElement(const Element& root);
  // Reads a sweep file and puts its referenced scenario inline (paths are
  // relative to the sweep file), so the document can travel to another host.
  static Element resolve(const DocumentReader& reader, const std::filesystem::path& file);

  std::size_t runCount() const;
  std::vector<SweepRun> expand() const;  // axes in document order, the first outermost, repetition innermost
  // Same sweep on any host => same id (the database keys runs by it). The
  // database name is not part of it.
  std::string id() const;
  // Run r's scenario: the sweep's with r's axis values and seed. The values
  // were checked before any run (ves::plugin::checkSweep), so this does not
  // validate again.
  Element runScenario(const SweepRun& r) const;
};

// A run's seed: from the base seed, the axis values and the repetition only.
std::uint64_t runSeed(std::uint64_t baseSeed, const std::vector<std::string>& paths,
                      const std::vector<std::string>& values, std::uint64_t repetition);

}  // namespace ves::open
