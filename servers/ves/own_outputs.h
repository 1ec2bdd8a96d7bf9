#pragma once
// How `ves` knows its own output files, so re-running a command over them
// replaces them while a user's file of the same name is refused.
#include <fstream>
#include <string>
#include <string_view>

#include "ves/open/output_target.h"
#include "ves/render/image.h"
#include "ves/render/video_encoder.h"

namespace ves::cli {

inline constexpr const char* kPlacementsHeader = "frame,agent,block,cell_x,cell_y";
// A trace's header: frame,agent,x,y,mode, the agent measures traced (the
// world's chosen ones, or --trace-columns), heading (radians, counter-
// clockwise from +x). A file whose first line is any such header (older
// VES's included) is a trace VES wrote.
inline constexpr const char* kTraceStart = "frame,agent,x,y,mode";
inline open::OwnFileTest ownTrace() {
  return [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line.rfind(kTraceStart, 0) != 0) return false;
    for (char c : line.substr(std::string_view(kTraceStart).size()))
      if (!(c == ',' || c == '_' || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))) return false;
    return true;
  };
}

inline open::OwnFileTest ownPng() {
  // The text chunk encodePng puts right after IHDR.
  return open::startsWithin(std::string("tEXt") + render::kPngSoftwareKey + '\0' + render::kPngSoftwareValue, 64);
}
// A PNG's text chunk or the comment encodeJpeg puts after the JFIF header.
inline open::OwnFileTest ownPicture() {
  return [png = ownPng(), jpeg = open::startsWithin(std::string(render::kPngSoftwareKey) + ": " + render::kPngSoftwareValue, 64)](
             const std::filesystem::path& p) { return png(p) || jpeg(p); };
}
// ffmpeg writes the comment into the metadata: at the end of an MP4 or MOV,
// in the header of an AVI, Matroska or WebM file.
inline open::OwnFileTest ownVideo() {
  return [end = open::endsWithin(render::kVideoComment, 4096), start = open::startsWithin(render::kVideoComment, 1 << 16)](
             const std::filesystem::path& p) { return end(p) || start(p); };
}

}  // namespace ves::cli
