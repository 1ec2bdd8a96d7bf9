#pragma once
// What a plugin keeps between frames, as named values a checkpoint stores and
// gives back exactly (reals as hexadecimal floating point, so every bit
// survives). A plugin that keeps state overrides Plugin::saveState and
// loadState; one that does not makes `save` refuse (see plugin-authoring.md).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ves/core/rng.h"
#include "ves/core/vec2.h"

namespace ves::plugin {

class PluginState {
 public:
  void put(std::string_view key, double v);
  void put(std::string_view key, std::int64_t v);
  void put(std::string_view key, std::uint64_t v);
  void put(std::string_view key, int v) { put(key, static_cast<std::int64_t>(v)); }
  void put(std::string_view key, std::uint32_t v) { put(key, static_cast<std::uint64_t>(v)); }
  void put(std::string_view key, bool v);
  void put(std::string_view key, const std::string& v);
  void put(std::string_view key, core::Vec2 v);
  void put(std::string_view key, const core::Rng& v);
  // A map of yes/no flags (e.g. which cells a block knows filled) as one "0101" text.
  void putFlags(std::string_view key, const std::vector<char>& flags);

  // Each throws std::runtime_error naming the key when it is missing or not of its type.
  double real(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  std::uint64_t natural(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& text(std::string_view key) const;
  core::Vec2 vec2(std::string_view key) const;
  void rng(std::string_view key, core::Rng& into) const;
  // Flags written by putFlags; throws unless there are exactly `count` of them.
  std::vector<char> flags(std::string_view key, std::size_t count) const;
  bool has(std::string_view key) const;
  // An entity of the world being restored, or core::kNoEntity; anything else
  // throws, so a damaged checkpoint cannot make a plugin index past the store.
  std::uint32_t entity(std::string_view key) const;
  void setEntityCount(std::uint32_t n) { entities_ = n; }
  std::uint32_t entityCount() const { return entities_; }

  // As stored in a checkpoint document.
  const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }
  void setEntry(std::string key, std::string value) { add(key, std::move(value)); }

 private:
  struct KeyHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view k) const { return std::hash<std::string_view>{}(k); }
  };
  void add(std::string_view key, std::string value);
  const std::string& raw(std::string_view key) const;
  std::vector<std::pair<std::string, std::string>> entries_;
  // Key to entry: a checkpoint of 200,000 food items was read in 125 s by scanning for each key.
  std::unordered_map<std::string, std::size_t, KeyHash, std::equal_to<>> byKey_;
  std::uint32_t entities_ = 0;
};

// A real written so that reading it back gives every bit (hexadecimal
// floating point), and read back; parseExactReal throws std::runtime_error
// naming `what` for text that is not a real.
std::string exactReal(double v);
double parseExactReal(std::string_view what, const std::string& text);

struct RayReading;

// Helpers for what many plugins keep: a sensor's ray readings, entity lists.
void saveRays(PluginState& s, std::span<const RayReading> rays);
void loadRays(const PluginState& s, std::span<RayReading> rays);  // as many as were saved, or throws
std::string idList(const std::vector<std::uint32_t>& ids);
std::vector<std::uint32_t> idList(const std::string& text);
// As idList, each an entity of the world being restored or core::kNoEntity.
std::vector<std::uint32_t> entityList(const PluginState& s, std::string_view key);

}  // namespace ves::plugin
