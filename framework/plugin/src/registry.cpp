#include "ves/plugin/registry.h"

#include <algorithm>
#include <stdexcept>

#include "ves/open/document_error.h"

namespace ves::plugin {

void Registry::add(PluginInfo info) {
  if (const PluginInfo* old = find(info.kind, info.label))
    throw std::runtime_error("duplicate " + std::string(kindName(info.kind)) + " plugin label '" + info.label +
                             "': registered by " + (old->module.empty() ? "<built in>" : old->module) + " and by " +
                             (info.module.empty() ? "<built in>" : info.module));
  items_.push_back(std::move(info));
}

const PluginInfo* Registry::find(Kind kind, std::string_view label) const {
  for (const PluginInfo& i : items_)
    if (i.kind == kind && i.label == label) return &i;
  return nullptr;
}

std::vector<std::string> Registry::labels(Kind kind) const {
  std::vector<std::string> out;
  for (const PluginInfo& i : items_)
    if (i.kind == kind) out.push_back(i.label);
  std::sort(out.begin(), out.end());
  return out;
}

const PluginInfo& Registry::require(Kind kind, std::string_view label, const open::Origin& where) const {
  if (const PluginInfo* i = find(kind, label)) return *i;
  std::string list;
  for (const std::string& l : labels(kind)) list += (list.empty() ? "" : ", ") + l;
  std::string folders;
  for (const std::string& f : searched_) folders += (folders.empty() ? "" : ", ") + f;
  throw open::DocumentError(where.source, where.line, where.column,
                            "unknown " + std::string(kindName(kind)) + " plugin '" + std::string(label) +
                                "'; known: " + (list.empty() ? "none" : list) +
                                (folders.empty() ? "" : "; plugin folders searched: " + folders + " (VES_PLUGIN_PATH adds more)"));
}

std::vector<const PluginInfo*> Registry::all() const {
  std::vector<const PluginInfo*> out;
  for (const PluginInfo& i : items_) out.push_back(&i);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) {
    return a->kind != b->kind ? a->kind < b->kind : a->label < b->label;
  });
  return out;
}

}  // namespace ves::plugin
