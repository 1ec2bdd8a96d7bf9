#include "ves/open/output_target.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "ves/open/document_error.h"

namespace ves::open {
namespace fs = std::filesystem;

namespace {
std::string systemError() { return std::strerror(errno); }

std::string readSome(const fs::path& p, std::size_t bytes, bool fromEnd) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  if (fromEnd) {
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(in.tellg());
    in.seekg(static_cast<std::streamoff>(size > bytes ? size - bytes : 0));
  }
  std::string s(bytes, '\0');
  in.read(s.data(), static_cast<std::streamsize>(bytes));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}
}  // namespace

OwnFileTest firstLineIs(std::string header) {
  return [header = std::move(header)](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::string line;
    return static_cast<bool>(std::getline(in, line)) && line == header;
  };
}

OwnFileTest startsWithin(std::string mark, std::size_t bytes) {
  return [mark = std::move(mark), bytes](const fs::path& p) { return readSome(p, bytes, false).find(mark) != std::string::npos; };
}

OwnFileTest endsWithin(std::string mark, std::size_t bytes) {
  return [mark = std::move(mark), bytes](const fs::path& p) { return readSome(p, bytes, true).find(mark) != std::string::npos; };
}

OwnFileTest isCheckpointDocument() { return startsWithin("<checkpoint", 512); }

OutputTarget::OutputTarget(std::string option, fs::path path, OwnFileTest isOwn, OutputRules rules)
    : option_(std::move(option)), path_(std::move(path)) {
  auto refuse = [&](const std::string& why) { return DocumentError(where(), why); };
  if (path_.empty() || !path_.has_filename()) throw refuse("expected a file name, not a folder");
  target_ = path_;
  struct stat st{};
  if (lstat(target_.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    // Followed, never replaced: the file the link names is the output.
    std::error_code ec;
    const fs::path real = fs::canonical(target_, ec);
    if (ec) throw refuse("is a symbolic link to a missing file or folder; give its target or another name");
    target_ = real;
  }
  if (stat(target_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw refuse("is a folder, not a file");
    if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
      if (rules.seekable)
        throw refuse(std::string("is a ") + (S_ISFIFO(st.st_mode) ? "FIFO" : "device") +
                     "; this output needs a regular file it can seek in");
      inPlace_ = true;
      writePath_ = target_;
      return;
    }
    if (!S_ISREG(st.st_mode)) throw refuse("is not a regular file (a socket or block device); VES writes only files, FIFOs and character devices");
    if (!rules.overwrite && !(isOwn && isOwn(target_)))
      throw refuse("exists and was not written by VES; add --overwrite to replace it, or give another name");
  } else if (errno != ENOENT) {
    throw refuse("cannot be examined: " + systemError());
  }
  const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw refuse("folder '" + dir.string() + "' does not exist");
  std::string stage = (dir / (target_.filename().string() + ".partial-XXXXXX")).string();
  std::vector<char> name(stage.begin(), stage.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) throw refuse("cannot write in folder '" + dir.string() + "': " + systemError());
  close(fd);
  writePath_ = name.data();
}

OutputTarget::~OutputTarget() {
  if (!done_) abandon();
}

void OutputTarget::abandon() {
  if (!inPlace_ && !done_) {
    std::error_code ec;
    fs::remove(writePath_, ec);
  }
  done_ = true;
}

void OutputTarget::commit() {
  if (done_) return;
  done_ = true;
  if (inPlace_) return;
  // The staging file was made private by mkstemp; an output is an ordinary file.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(writePath_.c_str(), 0666 & ~mask);
  std::error_code ec;
  fs::rename(writePath_, target_, ec);
  if (ec) {
    fs::remove(writePath_, ec);
    throw std::runtime_error(where() + ": cannot be put in place: " + ec.message());
  }
}

OutputStream::OutputStream(std::string option, fs::path path, OwnFileTest isOwn, OutputRules rules)
    : target_(std::move(option), std::move(path), std::move(isOwn), rules) {
  out_.open(target_.writePath(), std::ios::binary | std::ios::trunc);
  if (!out_) throw DocumentError(target_.where(), "cannot open for writing: " + systemError());
}

void OutputStream::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  const std::string why = written ? std::string() : systemError();
  out_.close();
  if (!written || !out_) {
    const std::string reason = why.empty() ? systemError() : why;
    target_.abandon();
    throw std::runtime_error(target_.where() + ": write failed: " + reason);
  }
  target_.commit();
}

void writeWhole(OutputTarget& target, std::string_view bytes) {
  const int fd = ::open(target.writePath().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  auto fail = [&](const std::string& why) {
    target.abandon();
    return std::runtime_error(target.where() + ": " + why);
  };
  if (fd < 0) throw fail("cannot open for writing: " + systemError());
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = systemError();
      close(fd);
      throw fail("write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (close(fd) != 0) throw fail("write failed: " + systemError());
  target.commit();
}

}  // namespace ves::open
