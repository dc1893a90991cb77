// A YAML tree that remembers, for every key and value, the file, line and column it
// came from, across includes, conditions, sweep values and command-line overrides,
// so that every error can point at the text that caused it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "util/errors.h"

namespace irl {

class ConfigNode {
 public:
  enum class Type { null, scalar, sequence, mapping };
  struct Entry;

  ConfigNode() = default;
  static ConfigNode scalar(std::string value, Origin origin);
  static ConfigNode mapping(Origin origin);
  static ConfigNode sequence(Origin origin);
  static ConfigNode null(Origin origin);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::null; }
  bool is_scalar() const { return type_ == Type::scalar; }
  bool is_sequence() const { return type_ == Type::sequence; }
  bool is_mapping() const { return type_ == Type::mapping; }
  /// "a mapping", "a list", "a scalar", "nothing": for messages.
  std::string type_name() const;

  const Origin& origin() const { return origin_; }
  const std::string& text() const { return scalar_; }
  const std::vector<ConfigNode>& items() const { return items_; }
  std::vector<ConfigNode>& items() { return items_; }
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }

  /// The value of `key` in a mapping, or nullptr.
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  /// Sets `key`, keeping the entry's position if it exists. Turns null into a mapping.
  void set(const std::string& key, ConfigNode value, Origin key_origin);
  /// Removes `key` if present.
  void erase(const std::string& key);
  /// Sets the dotted `path` (a.b.c), creating mappings on the way; a mapping value is
  /// merged into what is there. Throws ConfigError when a non-mapping is in the way.
  void set_path(const std::string& path, ConfigNode value, const Origin& key_origin);
  /// Deep merge: entries of `over` replace or extend this node's.
  void merge(const ConfigNode& over);

  /// The tree as YAML text (block style, keys in order).
  std::string to_yaml() const;

 private:
  Type type_ = Type::null;
  Origin origin_;
  std::string scalar_;
  std::vector<ConfigNode> items_;
  std::vector<Entry> entries_;
};

struct ConfigNode::Entry {
  std::string key;
  Origin key_origin;
  ConfigNode value;
};

/// Parses a YAML file; a missing file or malformed YAML is a ConfigError at the
/// position the parser stopped.
ConfigNode load_yaml_file(const std::filesystem::path& path, const std::string& display_name);
/// Parses YAML text; origins carry `display_name` (e.g. "command line").
ConfigNode parse_yaml(const std::string& text, const std::string& display_name);

/// Splits "a.b.c" into {"a", "b", "c"}.
std::vector<std::string> split_path(const std::string& path);

}  // namespace irl
