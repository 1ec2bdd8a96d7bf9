#pragma once
// How `ves` knows its own output files, so re-running a command over them
// replaces them while a user's file of the same name is refused.
#include <string>

#include "ves/open/output_target.h"
#include "ves/render/image.h"
#include "ves/render/video_encoder.h"

namespace ves::cli {

inline constexpr const char* kPlacementsHeader = "frame,agent,block,cell_x,cell_y";
// heading: radians, counter-clockwise from +x (the body's yaw).
inline constexpr const char* kTraceHeader = "frame,agent,x,y,mode,holding,heading";
inline constexpr const char* kOldTraceHeader = "frame,agent,x,y,mode,holding";  // before the heading column

inline open::OwnFileTest ownTrace() {
  return [now = open::firstLineIs(kTraceHeader), old = open::firstLineIs(kOldTraceHeader)](const std::filesystem::path& p) {
    return now(p) || old(p);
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
