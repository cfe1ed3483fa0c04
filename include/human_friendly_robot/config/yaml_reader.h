/// @file yaml_reader.h
/// Strict reading of YAML mappings into plain params structs (ROS-free).
///
/// Every params loader in the package (robot config, fusion, vpf, bridge,
/// scenarios) reads through YamlReader, so that an unknown key, a value of the
/// wrong type or a missing required key each produce one error that names the
/// source (file or parameter namespace), the key path and the reason. The ROS
/// side turns a private parameter namespace into a YAML::Node first, so
/// nodelets and the simulator share one loader per struct.
#pragma once

#include "human_friendly_robot/common/geometry.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hfr::config {

/// Errors collected while reading one source.
struct ReadErrors
{
  std::string source;               ///< file name or parameter namespace
  std::vector<std::string> items;   ///< "<source>: <key path>: <reason>"
  void add(const std::string& path, const std::string& reason);
  bool empty() const { return items.empty(); }
  std::string joined() const;       ///< one error per line
};

/// Thrown by loaders when a source has errors; what() lists every error.
class ConfigError : public std::runtime_error
{
public:
  explicit ConfigError(const std::vector<std::string>& errors);
  const std::vector<std::string>& errors() const { return errors_; }

private:
  std::vector<std::string> errors_;
};

/// A view of one YAML mapping. Reads record the key as known; finish() reports
/// every key that was never read. Missing optional keys leave the value as is
/// (the struct's in-class default is the single source of defaults).
class YamlReader
{
public:
  /// @param node   the mapping (a null node reads as an empty mapping)
  /// @param path   key path of this mapping inside the source ("" at the top)
  /// @param errors where problems go (must outlive the reader)
  YamlReader(YAML::Node node, std::string path, ReadErrors& errors);

  /// Optional scalar or fixed list: leaves @p value unchanged when absent.
  template <class T>
  void get(const std::string& key, T& value) { readKey(key, value, false); }

  /// Required: records an error when absent.
  template <class T>
  void require(const std::string& key, T& value) { readKey(key, value, true); }

  bool has(const std::string& key) const;

  /// A nested mapping; absent -> an empty mapping (or an error if required).
  YamlReader child(const std::string& key, bool required = false);

  /// A sequence of mappings; absent -> empty (or an error if required).
  std::vector<YamlReader> list(const std::string& key, bool required = false);

  /// Reports every key of this mapping that no get/require/child/list touched.
  void finish();

  /// Records a range or consistency problem about @p key of this mapping.
  void error(const std::string& key, const std::string& reason);

  const std::string& path() const { return path_; }
  ReadErrors& errors() { return *errors_; }

private:
  template <class T>
  void readKey(const std::string& key, T& value, bool required);
  std::string keyPath(const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  ReadErrors* errors_;
  std::set<std::string> used_;
};

/// Loads a YAML file; parse errors become ReadErrors entries (line and column).
YAML::Node loadFile(const std::string& file, ReadErrors& errors);

/// loadFile() for callers that stop at the first bad file.
/// @throws ConfigError naming @p file and the problem.
YAML::Node loadFileOrThrow(const std::string& file);

}  // namespace hfr::config
