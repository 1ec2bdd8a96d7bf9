#include "ves/open/command.h"

#include "ves/open/document_error.h"
#include "ves/open/value_text.h"
#include "ves/open/xml_writer.h"

namespace ves::open {

const DataValue* Command::find(std::string_view key) const {
  for (const DataValuePair& d : data)
    if (d.name == key) return &d.value;
  return nullptr;
}

Command& Command::add(std::string key, DataValue value) {
  data.push_back({std::move(key), std::move(value)});
  return *this;
}

Command Command::fromElement(const Element& root) {
  if (root.name != "command")
    throw DocumentError(root.source, root.line, root.column, "expected <command>, found <" + root.name + ">");
  Command c;
  c.name = root.attributeOr("name", "");
  for (const Element* d : root.childrenNamed("data")) {
    if (d->children.empty())
      throw DocumentError(d->source, d->line, d->column, "<data> holds no value");
    const Element& v = d->children.front();
    DataValuePair pair;
    pair.name = d->attributeOr("name", "");
    auto bad = [&] { return DocumentError(v.source, v.line, v.column, "<" + v.name + "> value '" + v.text + "' is not valid"); };
    if (v.name == "double") {
      auto x = toDouble(v.text);
      if (!x) throw bad();
      pair.value = *x;
    } else if (v.name == "integer") {
      auto x = toInteger(v.text);
      if (!x) throw bad();
      pair.value = *x;
    } else if (v.name == "string") {
      pair.value = v.text;
    } else if (v.name == "boolean") {
      auto x = toBoolean(v.text);
      if (!x) throw bad();
      pair.value = *x;
    } else if (v.name == "document") {
      if (v.children.size() != 1) throw DocumentError(v.source, v.line, v.column, "<document> holds exactly one element");
      pair.value = v.children.front();
    } else {
      throw DocumentError(v.source, v.line, v.column, "unknown value type <" + v.name + ">");
    }
    c.data.push_back(std::move(pair));
  }
  return c;
}

Element Command::toElement() const {
  Element root;
  root.name = "command";
  root.setAttribute("name", name);
  for (const DataValuePair& d : data) {
    Element de;
    de.name = "data";
    de.setAttribute("name", d.name);
    Element v;
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, double>) { v.name = "double"; v.text = formatDouble(x); }
          else if constexpr (std::is_same_v<T, std::int64_t>) { v.name = "integer"; v.text = std::to_string(x); }
          else if constexpr (std::is_same_v<T, std::string>) { v.name = "string"; v.text = x; }
          else if constexpr (std::is_same_v<T, bool>) { v.name = "boolean"; v.text = x ? "true" : "false"; }
          else { v.name = "document"; v.children.push_back(x); }
        },
        d.value);
    de.children.push_back(std::move(v));
    root.children.push_back(std::move(de));
  }
  return root;
}

}  // namespace ves::open
