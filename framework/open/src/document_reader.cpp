#include "ves/open/document_reader.h"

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

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>

#include "ves/open/document_error.h"
#include "ves/open/install_layout.h"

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
  explicit TreeBuilder(std::string source) : source_(std::move(source)) {}

  void setDocumentLocator(const x::Locator* const locator) override { locator_ = locator; }

  void startElement(const XMLCh* const, const XMLCh* const localname, const XMLCh* const,
                    const x::Attributes& attrs) override {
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
  void error(const x::SAXParseException& e) override { stop(e); }
  void fatalError(const x::SAXParseException& e) override { stop(e); }

  Element takeRoot() { return std::move(root_); }

 private:
  [[noreturn]] void stop(const x::SAXParseException& e) {
    throw StopParse{static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()), utf8(e.getMessage()),
                    utf8(e.getSystemId())};
  }

  std::string source_;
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

// Xerces reports attribute faults just past the start tag's '>' and does not
// say which attribute; find the tag there and name the attribute whose value
// the message quotes (or the one it names).
std::string blameAttribute(std::string_view text, int line, int column, const std::string& message) {
  std::size_t end = offsetOf(text, line, column);
  if (end == 0) return {};
  std::size_t lt = text.rfind('<', end - 1);
  if (lt == std::string_view::npos) return {};
  std::string tag(text.substr(lt, end - lt));
  static const std::regex nameRe(R"(^<([A-Za-z_][\w.-]*))");
  std::smatch m;
  if (!std::regex_search(tag, m, nameRe)) return {};
  std::string element = m[1];
  if (message.find("attribute '") != std::string::npos) return " (in <" + element + ">)";
  static const std::regex quoted(R"('([^']*)')");
  if (!std::regex_search(message, m, quoted)) return " (in <" + element + ">)";
  std::string value = m[1];
  static const std::regex attrRe(R"(([A-Za-z_][\w.-]*)\s*=\s*(\"([^\"]*)\"|'([^']*)'))");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attrRe); it != std::sregex_iterator(); ++it) {
    std::string v = (*it)[3].matched ? (*it)[3].str() : (*it)[4].str();
    if (v == value) return " (attribute '" + (*it)[1].str() + "' of <" + element + ">)";
  }
  return " (in <" + element + ">)";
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
    XMLString16 path(schemaFile.string());
    if (!loader->loadGrammar(path.p, x::Grammar::SchemaGrammarType, true))
      throw StopParse{0, 0, "could not load the schema", {}};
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

Element DocumentReader::readFile(const std::filesystem::path& file, std::string_view expectedRoot) const {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw DocumentError(name, "is a directory, not a document");
  auto size = std::filesystem::file_size(file, ec);
  if (ec) throw DocumentError(name, "cannot read: " + ec.message());
  if (size > sizeLimit_)
    throw DocumentError(name, "document is " + std::to_string(size) + " bytes, over the limit of " +
                                  std::to_string(sizeLimit_) + " bytes; refused before parsing");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DocumentError(name, "cannot open for reading");
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  return readString(text, name, expectedRoot);
}

Element DocumentReader::readString(std::string_view text, std::string_view sourceName,
                                   std::string_view expectedRoot) const {
  const std::string source(sourceName);
  if (text.size() > sizeLimit_)
    throw DocumentError(source, "document is " + std::to_string(text.size()) + " bytes, over the limit of " +
                                    std::to_string(sizeLimit_) + " bytes; refused before parsing");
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
  reader->setContentHandler(&builder);
  reader->setErrorHandler(&builder);
  reader->setLexicalHandler(&builder);
  reader->setEntityResolver(&builder);

  x::MemBufInputSource input(reinterpret_cast<const XMLByte*>(text.data()), text.size(), "document");
  try {
    reader->parse(input);
  } catch (const StopParse& s) {
    throw DocumentError(source, s.line, s.column, s.message + blameAttribute(text, s.line, s.column, s.message));
  } catch (const x::SAXParseException& e) {
    throw DocumentError(source, static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()),
                        utf8(e.getMessage()));
  } catch (const x::XMLException& e) {
    throw DocumentError(source, static_cast<int>(e.getSrcLine()), 1, utf8(e.getMessage()));
  } catch (const x::OutOfMemoryException&) {
    throw DocumentError(source, "out of memory while parsing");
  }
  Element root = builder.takeRoot();
  if (!expectedRoot.empty() && root.name != expectedRoot)
    throw DocumentError(source, root.line, root.column,
                        "expected a <" + std::string(expectedRoot) + "> document, found <" + root.name + ">");
  return root;
}

std::filesystem::path defaultSchemaFile() {
  if (const char* dir = std::getenv("VES_SCHEMA_DIR"); dir && *dir) return std::filesystem::path(dir) / "ves.xsd";
  return shareDir() / "schema" / "ves.xsd";
}

}  // namespace ves::open
