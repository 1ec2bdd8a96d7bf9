#pragma once
// Axis labels in words with units for `ves report`'s figures, e.g.
// agents.sensor[block].range -> "block-sensor range (ft)", from the sweep's
// own scenario and the plugins' declared units.
#include <string>

#include "ves/open/document_reader.h"
#include "ves/plugin/registry.h"

namespace ves::cli {

struct ReportLabels {
  std::string x, y;  // the two axes (y empty for a one-axis sweep)
  std::string time;  // "time to completion (frames; 60 frames = 1 s)"
  std::string frames;  // "60 frames = 1 s": how long a frame is, for measures in frames
};

// sweepDocument: the <sweep> text stored with the results (may be empty, as in
// a database written by hand: then the paths themselves are the labels).
ReportLabels reportLabels(const std::string& xPath, const std::string& yPath, const std::string& sweepDocument,
                          const open::DocumentReader& reader, const plugin::Registry& registry);

}  // namespace ves::cli
