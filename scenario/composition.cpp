#include "scenario/composition.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "common/data_files.hpp"
#include "common/names.hpp"

namespace indisim::scenario {
namespace fs = std::filesystem;

namespace {

// Bounds of what composing a scenario may cost, checked before anything is expanded: YAML aliases
// make a document of a few hundred bytes expand to billions of nodes when it is merged, cloned or
// walked, and includes can fan out (each file including the next several times).
constexpr std::uintmax_t kMaxFileBytes = 1 << 20;  // bytes of one file
constexpr std::size_t kMaxNodes = 100'000;         // nodes of one document, aliases expanded
constexpr std::size_t kMaxTextBytes = 4 << 20;     // bytes of its scalars, aliases expanded
constexpr int kMaxIncludedFiles = 64;              // files read by one composition, in total

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

struct Expansion {
  std::size_t nodes = 0;
  std::size_t text_bytes = 0;
};

// Walks a document as its users will (aliases expanded) within the bounds above, and rejects
// duplicate keys in a mapping (YAML says they are an error; yaml-cpp keeps both and the first
// silently wins) and keys that are not scalars. `where` names the document in errors.
void inspect(const YAML::Node& node, const std::string& path, const std::string& where,
             Expansion& expansion) {
  if (++expansion.nodes > kMaxNodes) {
    throw config::ConfigError(path, where + " expands to more than " + std::to_string(kMaxNodes) +
                                        " YAML nodes (aliases count once per use)");
  }
  if (node.IsScalar()) {
    expansion.text_bytes += node.Scalar().size();
    if (expansion.text_bytes > kMaxTextBytes) {
      throw config::ConfigError(path, where + " expands to more than " +
                                          std::to_string(kMaxTextBytes) +
                                          " bytes of values (aliases count once per use)");
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      inspect(node[i], path + "[" + std::to_string(i) + "]", where, expansion);
  } else if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& item : node) {
      if (!item.first.IsScalar()) throw config::ConfigError(path, "a key must be a name");
      const std::string key = item.first.Scalar();
      if (!keys.insert(key).second)
        throw config::ConfigError(child_path(path, key), "duplicate key in " + where);
      inspect(item.second, child_path(path, key), where, expansion);
    }
  }
}

// Counts YAML aliases while parsing (yaml-cpp's Node API does not show them).
class AliasCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++aliases; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  int aliases = 0;
};

bool has_alias(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  AliasCounter counter;
  // The first document only: it is all YAML::Load reads, and yaml-cpp 0.7 reports a next document
  // forever after some malformed text ("[0], x" then "{}s" on the next line).
  parser.HandleNextDocument(counter);
  return counter.aliases > 0;
}

YAML::Node read_yaml_file(const fs::path& file, const std::string& key_path) {
  std::error_code error;
  if (fs::is_directory(file, error))
    throw config::ConfigError(key_path, file.string() + " is a directory, not a YAML file");
  std::ifstream in(file);
  if (!in) throw config::ConfigError(key_path, "cannot read file " + file.string());
  const auto size = fs::file_size(file, error);
  if (!error && size > kMaxFileBytes) {
    throw config::ConfigError(
        key_path, file.string() + " is larger than " + std::to_string(kMaxFileBytes) + " bytes");
  }
  try {
    YAML::Node node = YAML::Load(in);
    if (node.IsNull()) return YAML::Node(YAML::NodeType::Map);
    if (!node.IsMap())
      throw config::ConfigError(key_path, file.string() + " is not a YAML mapping");
    Expansion expansion;
    inspect(node, "", file.string(), expansion);
    return node;
  } catch (const YAML::Exception& error) {
    throw config::ConfigError(key_path, file.string() + ": " + error.what());
  }
}

// Deep merge: maps merge key by key, anything else in `over` replaces `base`.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base || !base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& item : over) {
    const std::string key = item.first.as<std::string>();
    out[key] = merge(out[key], item.second);
  }
  return out;
}

YAML::Node load_with_includes(const fs::path& file, const std::string& key_path, int depth,
                              int& files_read) {
  if (depth > 16) throw config::ConfigError(key_path, "include nesting deeper than 16");
  if (++files_read > kMaxIncludedFiles) {
    throw config::ConfigError(
        key_path, "more than " + std::to_string(kMaxIncludedFiles) + " files included in total");
  }
  YAML::Node own = read_yaml_file(file, key_path);
  resolve_library_paths(own, file.parent_path());
  YAML::Node result(YAML::NodeType::Map);
  if (own["include"]) {
    const YAML::Node includes = own["include"];
    std::vector<std::string> names;
    if (includes.IsScalar())
      names.push_back(includes.Scalar());
    else if (includes.IsSequence()) {
      for (const auto& item : includes) {
        if (!item.IsScalar()) throw config::ConfigError("include", "expected a list of file names");
        names.push_back(item.Scalar());
      }
    } else {
      throw config::ConfigError("include", "expected a file name or a list of file names");
    }
    for (const auto& name : names) {
      result = merge(
          result, load_with_includes(file.parent_path() / name, "include", depth + 1, files_read));
    }
    own.remove("include");
  }
  return merge(result, own);
}

std::vector<fs::path> profile_directories(const fs::path& scenario_file) {
  std::vector<fs::path> out{scenario_file.parent_path() / ".." / "sensors"};
  if (const char* env = std::getenv("INDISIM_CONFIG_DIR")) out.push_back(fs::path(env) / "sensors");
  out.push_back(data_file("sensors"));
  return out;
}

// The profiles profile_directories() offer, sorted, each name once.
std::vector<std::string> profile_names(const fs::path& scenario_file) {
  std::set<std::string> names;
  for (const auto& directory : profile_directories(scenario_file)) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(directory, error)) {
      if (entry.path().extension() == ".yaml") names.insert(entry.path().stem().string());
    }
  }
  return {names.begin(), names.end()};
}

void collect_leaf_paths(const YAML::Node& node, const std::string& path,
                        std::set<std::string>& out) {
  if (node.IsMap() && node.size() > 0) {
    for (const auto& item : node) {
      collect_leaf_paths(item.second, path + "." + item.first.as<std::string>(), out);
    }
    return;
  }
  out.insert(path);
}

}  // namespace

void resolve_library_paths(YAML::Node& document, const fs::path& directory) {
  const auto resolve = [&](YAML::Node block) {
    if (!block.IsMap() || !block["library"] || !block["library"].IsScalar()) return;
    const fs::path library = block["library"].Scalar();
    if (library.empty() || library.is_absolute()) return;
    block["library"] = fs::absolute(directory / library).lexically_normal().string();
  };
  if (!document.IsMap()) return;
  if (document["controller"]) resolve(document["controller"]);
  if (document["controllers"] && document["controllers"].IsMap()) {
    for (const auto& item : document["controllers"]) resolve(item.second);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment, config::LoadContext& context) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw config::ConfigError(assignment, "expected KEY=VALUE");
  }
  const std::string path = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  YAML::Node value;
  try {
    // A value on the command line has no use for aliases; refused, they cannot expand.
    if (has_alias(text)) throw config::ConfigError(path, "YAML aliases (*name) are not accepted");
    value = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw config::ConfigError(path, "value is not valid YAML: " + std::string(error.what()));
  }
  Expansion expansion;
  inspect(value, path, "the value", expansion);
  std::vector<std::string> parts;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '.');) {
    if (part.empty()) throw config::ConfigError(path, "empty key in path");
    parts.push_back(part);
  }
  // Walk with fresh handles: yaml-cpp's operator[] on a reused Node would rebind, not descend.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      throw config::ConfigError(path, "'" + parts[i] + "' is not a mapping");
    }
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = merge(chain.back()[parts.back()], value);
  collect_leaf_paths(value, path, context.command_line_paths);
}

YAML::Node resolve_scenario_file(const fs::path& file, const std::vector<std::string>& overrides,
                                 config::LoadContext& context) {
  int files_read = 0;
  YAML::Node root = load_with_includes(file, "", 0, files_read);
  for (const auto& assignment : overrides) apply_override(root, assignment, context);
  // What the files named is absolute by now: this resolves the --set values.
  resolve_library_paths(root, file.parent_path());
  if (!root["name"]) root["name"] = file.stem().string();
  const YAML::Node sensors = root["sensors"];
  if (sensors && sensors.IsMap() && sensors["profile"]) {
    if (!sensors["profile"].IsScalar())
      throw config::ConfigError("sensors.profile", "expected the name of a sensor profile");
    const std::string profile = sensors["profile"].Scalar();
    std::optional<YAML::Node> base;
    for (const auto& directory : profile_directories(file)) {
      // A name the file system cannot look up (longer than a file name may be) names no profile.
      std::error_code error;
      if (fs::exists(directory / (profile + ".yaml"), error)) {
        base = read_yaml_file(directory / (profile + ".yaml"), "sensors.profile");
        break;
      }
    }
    if (!base) {
      throw config::ConfigError("sensors.profile", "no sensor profile named '" + profile + "'" +
                                                       suggestion(profile, profile_names(file)));
    }
    base->remove("profile");
    root["sensors"] = merge(*base, sensors);
  }
  return root;
}

std::string emit_yaml(const YAML::Node& root) {
  YAML::Emitter emitter;
  emitter.SetDoublePrecision(17);
  emitter << root;
  return std::string(emitter.c_str()) + "\n";
}

void append_swaps(YAML::Node& root, const std::vector<std::string>& swaps) {
  for (const auto& swap : swaps) {
    const auto colon = swap.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == swap.size()) {
      throw config::ConfigError("--swap", "expected T:NAME, got '" + swap + "'");
    }
    YAML::Node item(YAML::NodeType::Map);
    try {
      item["t_s"] = std::stod(swap.substr(0, colon));
    } catch (const std::exception&) {
      throw config::ConfigError("--swap",
                                "'" + swap.substr(0, colon) + "' is not a time in seconds");
    }
    item["to"] = swap.substr(colon + 1);
    root["swaps"].push_back(item);
  }
}

}  // namespace indisim::scenario
