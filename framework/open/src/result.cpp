#include "ves/open/result.h"

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {

Result Result::fromElement(const Element& root) {
  if (root.name != "result")
    throw DocumentError(root.source, root.line, root.column, "expected <result>, found <" + root.name + ">");
  auto i = [&](std::string_view k) { return toInteger(root.attributeOr(k, "0")).value_or(0); };
  Result r;
  r.scenario = root.attributeOr("scenario", "");
  r.seed = static_cast<std::uint64_t>(i("seed"));
  r.frames = static_cast<std::uint64_t>(i("frames"));
  r.completed = toBoolean(root.attributeOr("completed", "false")).value_or(false);
  r.blocksPlaced = static_cast<int>(i("blocks-placed"));
  r.blocksTotal = static_cast<int>(i("blocks-total"));
  r.reason = root.attributeOr("reason", "");
  r.wallSeconds = toDouble(root.attributeOr("wall-seconds", "0")).value_or(0);
  r.stuckAgents = static_cast<int>(i("stuck-agents"));
  for (const Element* a : root.childrenNamed("agent"))
    r.blocksPerAgent.push_back(static_cast<int>(toInteger(a->attributeOr("blocks-placed", "0")).value_or(0)));
  return r;
}

Element Result::toElement() const {
  Element root;
  root.name = "result";
  root.setAttribute("scenario", scenario);
  root.setAttribute("seed", std::to_string(seed));
  root.setAttribute("frames", std::to_string(frames));
  root.setAttribute("completed", completed ? "true" : "false");
  root.setAttribute("blocks-placed", std::to_string(blocksPlaced));
  root.setAttribute("blocks-total", std::to_string(blocksTotal));
  if (!reason.empty()) root.setAttribute("reason", reason);
  root.setAttribute("wall-seconds", formatDouble(wallSeconds));
  root.setAttribute("stuck-agents", std::to_string(stuckAgents));
  for (std::size_t k = 0; k < blocksPerAgent.size(); ++k) {
    Element e;
    e.name = "agent";
    e.setAttribute("index", std::to_string(k));
    e.setAttribute("blocks-placed", std::to_string(blocksPerAgent[k]));
    root.children.push_back(std::move(e));
  }
  return root;
}

}  // namespace ves::open
