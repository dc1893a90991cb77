#include "config/config_node.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "irl/file_io.h"

namespace irl {

ConfigNode ConfigNode::scalar(std::string value, Origin origin) {
  ConfigNode n;
  n.type_ = Type::scalar;
  n.scalar_ = std::move(value);
  n.origin_ = std::move(origin);
  return n;
}

ConfigNode ConfigNode::null(Origin origin) {
  ConfigNode n;
  n.origin_ = std::move(origin);
  return n;
}

ConfigNode ConfigNode::sequence(Origin origin) {
  ConfigNode n;
  n.type_ = Type::sequence;
  n.origin_ = std::move(origin);
  return n;
}

ConfigNode ConfigNode::mapping(Origin origin) {
  ConfigNode n;
  n.type_ = Type::mapping;
  n.origin_ = std::move(origin);
  return n;
}

std::string ConfigNode::type_name() const {
  switch (type_) {
    case Type::null:
      return "nothing";
    case Type::scalar:
      return "a scalar";
    case Type::sequence:
      return "a list";
    case Type::mapping:
      return "a mapping";
  }
  return "?";
}

const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}

ConfigNode* ConfigNode::find(const std::string& key) {
  for (auto& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}

void ConfigNode::set(const std::string& key, ConfigNode value, Origin key_origin) {
  if (type_ == Type::null) type_ = Type::mapping;
  for (auto& e : entries_) {
    if (e.key == key) {
      e.value = std::move(value);
      e.key_origin = std::move(key_origin);
      return;
    }
  }
  entries_.push_back({key, std::move(key_origin), std::move(value)});
}

void ConfigNode::erase(const std::string& key) {
  std::erase_if(entries_, [&](const Entry& e) { return e.key == key; });
}

void ConfigNode::set_path(const std::string& path, ConfigNode value, const Origin& key_origin) {
  const auto parts = split_path(path);
  ConfigNode* node = this;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!walked.empty()) walked += '.';
    walked += parts[i];
    ConfigNode* child = node->find(parts[i]);
    if (child == nullptr) {
      node->set(parts[i], ConfigNode::mapping(key_origin), key_origin);
      child = node->find(parts[i]);
    } else if (child->is_null()) {
      *child = ConfigNode::mapping(key_origin);
    } else if (!child->is_mapping()) {
      throw ConfigError(Diagnostic{key_origin, path,
                                   "cannot set: '" + walked + "' is " + child->type_name() +
                                       " (at " + child->origin().where() + "), not a mapping"});
    }
    node = child;
  }
  ConfigNode* existing = node->find(parts.back());
  if (existing != nullptr && existing->is_mapping() && value.is_mapping()) {
    existing->merge(value);
  } else {
    node->set(parts.back(), std::move(value), key_origin);
  }
}

void ConfigNode::merge(const ConfigNode& over) {
  if (!is_mapping() || !over.is_mapping()) {
    *this = over;
    return;
  }
  for (const auto& e : over.entries_) {
    ConfigNode* mine = find(e.key);
    if (mine != nullptr && mine->is_mapping() && e.value.is_mapping()) {
      mine->merge(e.value);
    } else {
      set(e.key, e.value, e.key_origin);
    }
  }
}

static void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.type()) {
    case ConfigNode::Type::null:
      out << YAML::Null;
      break;
    case ConfigNode::Type::scalar:
      out << n.text();
      break;
    case ConfigNode::Type::sequence:
      // Lists of scalars on one line; lists of mappings one item a line.
      if (std::all_of(n.items().begin(), n.items().end(),
                      [](const ConfigNode& i) { return i.is_scalar(); }))
        out << YAML::Flow;
      out << YAML::BeginSeq;

      for (const auto& item : n.items()) emit(out, item);
      out << YAML::EndSeq;
      break;
    case ConfigNode::Type::mapping:
      if (n.entries().empty()) out << YAML::Flow;
      out << YAML::BeginMap;

      for (const auto& e : n.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

std::string ConfigNode::to_yaml() const {
  YAML::Emitter out;
  emit(out, *this);
  return std::string(out.c_str()) + "\n";
}

static Origin origin_of(const YAML::Mark& mark, const std::string& file) {
  return Origin{file, mark.line + 1, mark.column + 1};
}

// Aliases (*name) repeat what their anchor holds, so a short text can stand for an
// exponentially large tree: `left` bounds the values one text may expand to.
constexpr std::size_t kMaxValues = 100000;

static ConfigNode convert(const YAML::Node& node, const std::string& file, std::size_t& left) {
  const Origin origin = origin_of(node.Mark(), file);
  if (left-- == 0)
    throw ConfigError(Diagnostic{origin, "",
                                 fmt::format("more than {} values (aliases expanded); a config "
                                             "is not this large",
                                             kMaxValues)});
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return ConfigNode::null(origin);
    case YAML::NodeType::Scalar:
      return ConfigNode::scalar(node.Scalar(), origin);
    case YAML::NodeType::Sequence: {
      ConfigNode n = ConfigNode::sequence(origin);
      for (const auto& item : node) n.items().push_back(convert(item, file, left));
      return n;
    }
    case YAML::NodeType::Map: {
      ConfigNode n = ConfigNode::mapping(origin);
      for (const auto& kv : node) {
        const Origin key_origin = origin_of(kv.first.Mark(), file);
        if (!kv.first.IsScalar())
          throw ConfigError(Diagnostic{key_origin, "", "a key must be a plain name"});
        const std::string key = kv.first.Scalar();
        if (n.find(key) != nullptr) throw ConfigError(Diagnostic{key_origin, key, "duplicate key"});
        n.set(key, convert(kv.second, file, left), key_origin);
      }
      return n;
    }
  }
  return {};
}

namespace {

// Where each document starts and where its root node is; nothing else is kept.
struct DocumentMarks final : YAML::EventHandler {
  std::vector<YAML::Mark> starts, roots;
  bool root_seen = false;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    roots.push_back(mark);
    root_seen = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}
  void node(const YAML::Mark& mark) {
    if (!root_seen) roots.back() = mark;
    root_seen = true;
  }
};

}  // namespace

ConfigNode parse_yaml(const std::string& text, const std::string& display_name) {
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7 returns empty documents forever, all at one
    // position, from text it cannot start a node with ("- a\n, b"; fixed upstream by
    // jbeder/yaml-cpp#1319), so look at three at most.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentMarks starts;
    for (int i = 0; i < 3 && parser.HandleNextDocument(starts); ++i) {
    }
    const auto& m = starts.starts;
    for (std::size_t i = 1; i < m.size(); ++i)
      if (m[i].pos == m[i - 1].pos)
        throw ConfigError(Diagnostic{origin_of(m[i], display_name), "",
                                     "malformed YAML: no value can start here"});
    if (m.size() > 1)
      throw ConfigError(
          Diagnostic{origin_of(starts.roots[1], display_name), "",
                     "more than one YAML document ('---'); a config is one document"});
    std::size_t left = kMaxValues;
    return convert(YAML::Load(text), display_name, left);

  } catch (const YAML::ParserException& e) {
    throw ConfigError(Diagnostic{origin_of(e.mark, display_name), "", "malformed YAML: " + e.msg});
  }
}

ConfigNode load_yaml_file(const std::filesystem::path& path, const std::string& display_name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(Diagnostic{Origin{display_name}, "", "cannot open file"});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_yaml(text.str(), display_name);
}

std::vector<std::string> split_path(const std::string& path) { return split(path, '.'); }

}  // namespace irl
