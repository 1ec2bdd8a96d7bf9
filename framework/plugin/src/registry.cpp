#include "ves/plugin/registry.h"

#include <algorithm>
#include <stdexcept>

#include "ves/open/document_error.h"

namespace ves::plugin {

void Registry::add(PluginInfo info) {
  if (const PluginInfo* old = find(info.kind, info.label))
    throw std::runtime_error("duplicate " + info.kindWord() + " plugin label '" + info.label +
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

namespace {

[[noreturn]] void unknown(const std::string& what, std::string_view label, const std::vector<std::string>& known,
                          const std::vector<std::string>& searched, const open::Origin& where) {
  std::string list;
  for (const std::string& l : known) list += (list.empty() ? "" : ", ") + l;
  std::string folders;
  for (const std::string& f : searched) folders += (folders.empty() ? "" : ", ") + f;
  throw open::DocumentError(where.source, where.line, where.column,
                            "unknown " + what + " plugin '" + std::string(label) + "'; known: " + (list.empty() ? "none" : list) +
                                (folders.empty() ? "" : "; plugin folders searched: " + folders + " (VES_PLUGIN_PATH adds more)"));
}

}  // namespace

const PluginInfo& Registry::require(Kind kind, std::string_view label, const open::Origin& where) const {
  if (const PluginInfo* i = find(kind, label)) return *i;
  unknown(std::string(kindName(kind)), label, labels(kind), searched_, where);
}

const PluginInfo* Registry::findPart(std::string_view element, std::string_view label) const {
  for (const PluginInfo& i : items_)
    if (i.kind == Kind::part && i.element == element && i.label == label) return &i;
  return nullptr;
}

const PluginInfo& Registry::requirePart(std::string_view element, std::string_view label, const open::Origin& where) const {
  if (const PluginInfo* i = findPart(element, label)) return *i;
  std::vector<std::string> known;
  for (const PluginInfo& i : items_)
    if (i.kind == Kind::part && i.element == element) known.push_back(i.label);
  std::sort(known.begin(), known.end());
  unknown(std::string(element), label, known, searched_, where);
}

const PluginInfo* Registry::forElement(std::string_view element, std::string_view label) const {
  if (const std::optional<Kind> kind = kindFromName(element); kind && *kind != Kind::part) return find(*kind, label);
  return findPart(element, label);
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
