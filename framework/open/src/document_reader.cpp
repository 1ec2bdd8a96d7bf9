#include "ves/open/document_reader.h"

#include "ves/open/xml_writer.h"

#include <set>

#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/framework/XMLGrammarPoolImpl.hpp>
#include <xercesc/sax/InputSource.hpp>
#include <xercesc/sax/Locator.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/Attributes.hpp>
#include <xercesc/sax2/DefaultHandler.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/OutOfMemoryException.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/SecurityManager.hpp>
#include <xercesc/util/TransService.hpp>
#include <xercesc/util/XMLException.hpp>
#include <xercesc/util/XMLUni.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"
#include "plain_message.h"

namespace ves::open {
namespace x = xercesc;

namespace {

std::string utf8(const XMLCh* s) {
  if (!s) return {};
  x::TranscodeToStr t(s, "UTF-8");
  return std::string(reinterpret_cast<const char*>(t.str()), t.length());
}

std::string utf8(const XMLCh* s, XMLSize_t length) {
  if (!s || length == 0) return {};
  x::TranscodeToStr t(s, length, "UTF-8");
  return std::string(reinterpret_cast<const char*>(t.str()), t.length());
}

struct XMLString16 {
  explicit XMLString16(const std::string& s) : p(x::XMLString::transcode(s.c_str())) {}
  ~XMLString16() { x::XMLString::release(&p); }
  XMLCh* p;
};

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Thrown from handlers to stop the scan at the first fault.
struct StopParse {
  int line, column;
  std::string message;
  std::string systemId;  // the file at fault when it is not the document (an included schema)
};

class TreeBuilder : public x::DefaultHandler {
 public:
  static constexpr std::size_t kMaxDepth = 64;
  explicit TreeBuilder(std::string source) : source_(std::move(source)) {}

  void setDocumentLocator(const x::Locator* const locator) override { locator_ = locator; }

  void startElement(const XMLCh* const, const XMLCh* const localname, const XMLCh* const,
                    const x::Attributes& attrs) override {
    // Elements are kept on a stack, not by recursion; the limit keeps the
    // finished tree's (recursive) copies and destruction shallow.
    if (stack_.size() >= kMaxDepth) {
      int line = locator_ ? static_cast<int>(locator_->getLineNumber()) : 1;
      int col = locator_ ? static_cast<int>(locator_->getColumnNumber()) : 1;
      throw StopParse{line, col, "elements nested more than " + std::to_string(kMaxDepth) + " deep", {}};
    }
    Element e;
    e.name = utf8(localname);
    e.source = source_;
    if (locator_) {
      e.line = static_cast<int>(locator_->getLineNumber());
      e.column = static_cast<int>(locator_->getColumnNumber());
    }
    for (XMLSize_t i = 0; i < attrs.getLength(); ++i)
      e.attributes.emplace_back(utf8(attrs.getLocalName(i)), utf8(attrs.getValue(i)));
    stack_.push_back(std::move(e));
  }

  void endElement(const XMLCh* const, const XMLCh* const, const XMLCh* const) override {
    Element e = std::move(stack_.back());
    stack_.pop_back();
    e.text = trim(e.text);
    if (stack_.empty()) root_ = std::move(e);
    else stack_.back().children.push_back(std::move(e));
  }

  void characters(const XMLCh* const chars, const XMLSize_t length) override {
    if (stack_.empty()) return;
    stack_.back().text += utf8(chars, length);
  }

  // A DOCTYPE is where entity declarations live; refusing it here stops the
  // scan before any of them is read, so no bomb or external entity expands.
  void startDTD(const XMLCh* const, const XMLCh* const, const XMLCh* const) override {
    int line = locator_ ? static_cast<int>(locator_->getLineNumber()) : 1;
    int col = locator_ ? static_cast<int>(locator_->getColumnNumber()) : 1;
    throw StopParse{line, col, "DOCTYPE declarations are not allowed (no DTDs or entities in VES documents)", {}};
  }

  x::InputSource* resolveEntity(const XMLCh* const, const XMLCh* const systemId) override {
    int line = locator_ ? static_cast<int>(locator_->getLineNumber()) : 1;
    int col = locator_ ? static_cast<int>(locator_->getColumnNumber()) : 1;
    throw StopParse{line, col, "external resource '" + utf8(systemId) + "' refused", {}};
  }

  void warning(const x::SAXParseException&) override {}
  // A validity error stops the parse, unless errors are being collected (ves
  // validate): then the parse goes on to find the next, up to a limit.
  void error(const x::SAXParseException& e) override {
    if (collected_.size() + 1 >= collectLimit_) stop(e);
    collected_.push_back(StopParse{static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()),
                                   utf8(e.getMessage()), utf8(e.getSystemId())});
  }
  void collectUpTo(std::size_t limit) { collectLimit_ = limit; }
  const std::vector<StopParse>& collected() const { return collected_; }
  void fatalError(const x::SAXParseException& e) override { stop(e); }

  Element takeRoot() { return std::move(root_); }

 private:
  [[noreturn]] void stop(const x::SAXParseException& e) {
    throw StopParse{static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()), utf8(e.getMessage()),
                    utf8(e.getSystemId())};
  }

  std::string source_;
  std::size_t collectLimit_ = 1;
  std::vector<StopParse> collected_;
  const x::Locator* locator_ = nullptr;
  std::vector<Element> stack_;
  Element root_;
};

// Byte offset of a 1-based line/column in text (columns count bytes; VES
// documents are ASCII in practice).
std::size_t offsetOf(std::string_view text, int line, int column) {
  std::size_t off = 0;
  for (int l = 1; l < line && off < text.size(); ++off)
    if (text[off] == '\n') ++l;
  return std::min(text.size(), off + static_cast<std::size_t>(std::max(0, column - 1)));
}

bool nameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool nameChar(char c) { return nameStart(c) || (c >= '0' && c <= '9') || c == '.' || c == '-'; }

// Xerces reports attribute faults just past the start tag's '>' and does not
// say which attribute; find the tag there and name the attribute whose value
// the message quotes ("attribute 'count' of <agents>"), or the element ("in
// <agents>"). A plain left-to-right scan: the
// text is untrusted, so nothing here may backtrack, recurse or copy it whole.
std::string blameAttribute(std::string_view text, int line, int column, const std::string& message) {
  constexpr std::size_t kMaxTag = 64 * 1024;  // a start tag longer than this is not worth a better message
  std::size_t end = offsetOf(text, line, column);
  if (end == 0) return {};
  std::size_t lt = text.rfind('<', end - 1);
  if (lt == std::string_view::npos || end - lt > kMaxTag) return {};
  std::string_view tag = text.substr(lt, end - lt);
  std::size_t i = 1;
  if (i >= tag.size() || !nameStart(tag[i])) return {};
  while (i < tag.size() && nameChar(tag[i])) ++i;
  if (i - 1 > 256) return {};
  const std::string element(tag.substr(1, i - 1));
  const std::string inElement = "in <" + element + ">";
  if (message.find("attribute '") != std::string::npos) return inElement;
  const std::size_t q0 = message.find('\'');
  const std::size_t q1 = q0 == std::string::npos ? q0 : message.find('\'', q0 + 1);
  if (q1 == std::string::npos) return inElement;
  const std::string_view value = std::string_view(message).substr(q0 + 1, q1 - q0 - 1);
  // name = "value" | name = 'value', one after another.
  while (i < tag.size()) {
    while (i < tag.size() && !nameStart(tag[i])) ++i;
    const std::size_t n0 = i;
    while (i < tag.size() && nameChar(tag[i])) ++i;
    const std::string_view name = tag.substr(n0, i - n0);
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t' || tag[i] == '\n' || tag[i] == '\r')) ++i;
    if (i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t' || tag[i] == '\n' || tag[i] == '\r')) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const char quote = tag[i++];
    const std::size_t v0 = i;
    while (i < tag.size() && tag[i] != quote) ++i;
    if (tag.substr(v0, i - v0) == value && name.size() <= 256)
      return "attribute '" + std::string(name) + "' of <" + element + ">";
    ++i;
  }
  return inElement;
}

// "attribute 'count' of <agents> must be at least 1 (got '0')", or Xerces's
// own words with where they apply.
// The element a Xerces message names ("... element 'gravity' ..."), or "".
std::string quotedElement(const std::string& message) {
  const std::size_t at = message.find("element '");
  if (at == std::string::npos) return {};
  const std::size_t from = at + 9, to = message.find('\'', from);
  return to == std::string::npos ? std::string() : message.substr(from, to - from);
}

std::string describeFault(std::string_view text, const StopParse& s) {
  const std::string where = blameAttribute(text, s.line, s.column, s.message);
  const std::string plain = plainSchemaMessage(s.message);
  if (where.empty()) return plain;
  if (plain != s.message && where.rfind("attribute", 0) == 0) return where + " " + plain;
  return plain + " (" + where + ")";
}

// World plugins' schema fragments: worlds/*.xsd beside the root schema, and
// any *.xsd in the folders of VES_PLUGIN_PATH (a third-party world's, next to
// its module). Sorted, so every reader builds the same grammar.
std::vector<std::filesystem::path> worldFragments(const std::filesystem::path& schemaFile) {
  std::vector<std::filesystem::path> dirs{schemaFile.parent_path() / "worlds"};
  if (const char* env = std::getenv("VES_PLUGIN_PATH"); env && *env) {
    std::stringstream ss(env);
    for (std::string d; std::getline(ss, d, ':');)
      if (!d.empty()) dirs.emplace_back(d);
  }
  std::vector<std::filesystem::path> found;
  for (const auto& d : dirs) {
    std::error_code ec;
    std::vector<std::filesystem::path> here;
    for (const auto& e : std::filesystem::directory_iterator(d, ec))
      if (e.path().extension() == ".xsd" && e.is_regular_file(ec)) here.push_back(std::filesystem::absolute(e.path()));
    std::sort(here.begin(), here.end());
    found.insert(found.end(), here.begin(), here.end());
  }
  return found;
}

// One schema that includes the root schema and every fragment, loaded from memory.
std::string composedSchema(const std::filesystem::path& root, const std::vector<std::filesystem::path>& fragments) {
  auto quoted = [](const std::filesystem::path& p) {
    std::string s;
    for (char c : p.string()) s += c == '"' ? std::string("%22") : c == ' ' ? std::string("%20") : std::string(1, c);
    return s;
  };
  std::string x = "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\" elementFormDefault=\"unqualified\">";
  x += "<xs:include schemaLocation=\"" + quoted(std::filesystem::absolute(root)) + "\"/>";
  for (const auto& f : fragments) x += "<xs:include schemaLocation=\"" + quoted(f) + "\"/>";
  return x + "</xs:schema>";
}

}  // namespace

struct DocumentReader::Impl {
  std::unique_ptr<x::XMLGrammarPool> pool;
  x::SecurityManager security;
};

DocumentReader::DocumentReader(const std::filesystem::path& schemaFile, std::size_t sizeLimit)
    : sizeLimit_(sizeLimit) {
  // Reference-counted by Xerces; paired with Terminate in the destructor.
  x::XMLPlatformUtils::Initialize();
  impl_ = std::make_unique<Impl>();
  impl_->pool = std::make_unique<x::XMLGrammarPoolImpl>(x::XMLPlatformUtils::fgMemoryManager);
  impl_->security.setEntityExpansionLimit(64);
  if (!std::filesystem::exists(schemaFile)) {
    impl_.reset();
    x::XMLPlatformUtils::Terminate();
    throw DocumentError(schemaFile.string(), "schema file not found (set VES_SCHEMA_DIR or reinstall)");
  }
  std::unique_ptr<x::SAX2XMLReader> loader(
      x::XMLReaderFactory::createXMLReader(x::XMLPlatformUtils::fgMemoryManager, impl_->pool.get()));
  TreeBuilder errors(schemaFile.string());
  loader->setErrorHandler(&errors);
  loader->setFeature(x::XMLUni::fgXercesSchemaFullChecking, true);
  try {
    const std::vector<std::filesystem::path> fragments = worldFragments(schemaFile);
    if (fragments.empty()) {
      XMLString16 path(schemaFile.string());
      if (!loader->loadGrammar(path.p, x::Grammar::SchemaGrammarType, true))
        throw StopParse{0, 0, "could not load the schema", {}};
    } else {
      const std::string text = composedSchema(schemaFile, fragments);
      x::MemBufInputSource source(reinterpret_cast<const XMLByte*>(text.data()), text.size(),
                                  (std::filesystem::absolute(schemaFile).parent_path() / "composed.xsd").c_str());
      if (!loader->loadGrammar(source, x::Grammar::SchemaGrammarType, true))
        throw StopParse{0, 0, "could not load the schema", {}};
    }
  } catch (const StopParse& s) {
    loader.reset();
    impl_.reset();
    x::XMLPlatformUtils::Terminate();
    std::string file = s.systemId.empty() ? schemaFile.string() : s.systemId;
    if (file.rfind("file://", 0) == 0) file = file.substr(7);
    throw DocumentError(file, s.line, s.column, "schema: " + s.message);
  }
  loader.reset();
  impl_->pool->lockPool();  // read-only from here on, so readers may share it across threads
}

DocumentReader::~DocumentReader() {
  impl_.reset();
  x::XMLPlatformUtils::Terminate();
}

std::string DocumentReader::fileText(const std::filesystem::path& file, std::string_view expectedRoot) const {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw DocumentError(name, "is a directory, not a document");
  auto size = std::filesystem::file_size(file, ec);
  if (ec) throw DocumentError(name, "cannot read: " + ec.message());
  if (size > sizeLimitFor(expectedRoot))
    throw DocumentError(name, "document is " + std::to_string(size) + " bytes, over the limit of " +
                                  std::to_string(sizeLimitFor(expectedRoot)) + " bytes; refused before parsing");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DocumentError(name, "cannot open for reading");
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  return text;
}

Element DocumentReader::readFile(const std::filesystem::path& file, std::string_view expectedRoot) const {
  return readString(fileText(file, expectedRoot), file.string(), expectedRoot);
}

std::vector<DocumentError> DocumentReader::allErrorsInFile(const std::filesystem::path& file, std::size_t limit, Element* root) const {
  return allErrors(fileText(file, {}), file.string(), {}, limit, root);
}

Element DocumentReader::readString(std::string_view text, std::string_view sourceName,
                                   std::string_view expectedRoot) const {
  const std::string source(sourceName);
  return parse(text, source, expectedRoot, 1, nullptr);
}

std::vector<DocumentError> DocumentReader::allErrors(std::string_view text, std::string_view sourceName,
                                                     std::string_view expectedRoot, std::size_t limit, Element* root) const {
  std::vector<DocumentError> found;
  try {
    Element e = parse(text, std::string(sourceName), expectedRoot, std::max<std::size_t>(limit, 1), &found);
    if (root) *root = std::move(e);
  } catch (const DocumentError& e) {
    found.push_back(e);
  }
  return found;
}

void DocumentReader::recheck(const Element& tree, std::string_view sourceName) const {
  parse(toXml(tree), std::string(sourceName), tree.name, 1, nullptr, false);
}

Element DocumentReader::parse(std::string_view text, const std::string& source, std::string_view expectedRoot,
                              std::size_t collectLimit, std::vector<DocumentError>* collected, bool bounded) const {
  if (bounded && text.size() > sizeLimitFor(expectedRoot))
    throw DocumentError(source, "document is " + std::to_string(text.size()) + " bytes, over the limit of " +
                                    std::to_string(sizeLimitFor(expectedRoot)) + " bytes; refused before parsing");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw DocumentError(source, 1, 1, "document is empty");
  if (auto nul = text.find('\0'); nul != std::string_view::npos) {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < nul; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else ++col;
    }
    throw DocumentError(source, line, col, "NUL byte: this is not an XML text document");
  }
  std::unique_ptr<x::SAX2XMLReader> reader(
      x::XMLReaderFactory::createXMLReader(x::XMLPlatformUtils::fgMemoryManager, impl_->pool.get()));
  reader->setFeature(x::XMLUni::fgSAX2CoreNameSpaces, true);
  reader->setFeature(x::XMLUni::fgSAX2CoreValidation, true);
  reader->setFeature(x::XMLUni::fgXercesDynamic, false);
  reader->setFeature(x::XMLUni::fgXercesSchema, true);
  reader->setFeature(x::XMLUni::fgXercesUseCachedGrammarInParse, true);
  reader->setFeature(x::XMLUni::fgXercesCacheGrammarFromParse, false);
  reader->setFeature(x::XMLUni::fgXercesLoadSchema, false);  // never a document's schemaLocation
  reader->setFeature(x::XMLUni::fgXercesLoadExternalDTD, false);
  reader->setFeature(x::XMLUni::fgXercesSkipDTDValidation, true);
  reader->setFeature(x::XMLUni::fgXercesDisableDefaultEntityResolution, true);
  reader->setFeature(x::XMLUni::fgXercesIdentityConstraintChecking, true);
  reader->setProperty(x::XMLUni::fgXercesSecurityManager, &impl_->security);

  TreeBuilder builder(source);
  builder.collectUpTo(collectLimit);
  reader->setContentHandler(&builder);
  reader->setErrorHandler(&builder);
  reader->setLexicalHandler(&builder);
  reader->setEntityResolver(&builder);

  x::MemBufInputSource input(reinterpret_cast<const XMLByte*>(text.data()), text.size(), "document");
  // Errors collected before the parse ended come first: they are earlier in the file.
  // One mistake makes several reports: an undeclared element is also out of
  // its parent's content model and has undeclared attributes; a fault of form
  // makes the text around it invalid too. Only the first of each is kept.
  auto flush = [&](const StopParse* fatal) {
    if (!collected) return;
    std::set<std::string> undeclared;
    std::set<std::pair<int, int>> positions;
    for (const StopParse& c : builder.collected()) {
      if (fatal && c.line >= fatal->line) break;
      const std::string element = quotedElement(c.message);
      if (!element.empty() && undeclared.count(element)) continue;
      if (c.message.find("no declaration found for element") != std::string::npos) {
        undeclared.insert(element);
        if (positions.count({c.line, c.column})) continue;  // an unknown namespace here said it already
      }
      positions.insert({c.line, c.column});
      collected->emplace_back(source, c.line, c.column, describeFault(text, c));
    }
  };
  try {
    reader->parse(input);
  } catch (const StopParse& s) {
    flush(&s);
    throw DocumentError(source, s.line, s.column, describeFault(text, s));
  } catch (const x::SAXParseException& e) {
    throw DocumentError(source, static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()),
                        utf8(e.getMessage()));
  } catch (const x::XMLException& e) {
    throw DocumentError(source, static_cast<int>(e.getSrcLine()), 1, utf8(e.getMessage()));
  } catch (const x::OutOfMemoryException&) {
    throw DocumentError(source, "out of memory while parsing");
  }
  flush(nullptr);
  if (collected && !collected->empty()) return {};
  Element root = builder.takeRoot();
  if (!expectedRoot.empty() && root.name != expectedRoot)
    throw DocumentError(source, root.line, root.column,
                        "expected a <" + std::string(expectedRoot) + "> document, found <" + root.name + ">");
  return root;
}

std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DocumentError(file.string(), "cannot open for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path defaultSchemaFile() {
  if (const char* dir = std::getenv("VES_SCHEMA_DIR"); dir && *dir) return std::filesystem::path(dir) / "ves.xsd";
  return shareDir() / "schema" / "ves.xsd";
}

}  // namespace ves::open
