#include "human_friendly_robot/config/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace hfr::config {

void ReadErrors::add(const std::string& path, const std::string& reason)
{
  std::string where = source.empty() ? path : (path.empty() ? source : source + ": " + path);
  items.push_back(where + ": " + reason);
}

std::string ReadErrors::joined() const
{
  std::string s;
  for (const auto& i : items) s += i + "\n";
  return s;
}

namespace {

std::string joinLines(const std::vector<std::string>& v)
{
  std::string s = "invalid configuration:";
  for (const auto& i : v) s += "\n  " + i;
  return s;
}

std::string describe(const YAML::Node& n)
{
  switch (n.Type())
  {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

// Scalar conversions. yaml-cpp's as<bool> accepts "y"/"n" and as<int> accepts
// "1.5" on some versions; we are stricter so that typos do not pass silently.
bool convert(const YAML::Node& n, double& out, std::string& why)
{
  if (!n.IsScalar()) { why = "expected a number, got " + describe(n); return false; }
  try
  {
    size_t used = 0;
    const std::string& s = n.Scalar();
    // YAML spells non-finite floats .nan / .inf, which stod does not read.
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf")
    {
      why = "must be finite, got " + describe(n);
      return false;
    }
    double v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    if (!std::isfinite(v)) { why = "must be finite, got " + describe(n); return false; }
    out = v;
    return true;
  }
  catch (const std::exception&)
  {
    why = "expected a number, got " + describe(n);
    return false;
  }
}

bool convert(const YAML::Node& n, int& out, std::string& why)
{
  if (!n.IsScalar()) { why = "expected an integer, got " + describe(n); return false; }
  try
  {
    size_t used = 0;
    const std::string& s = n.Scalar();
    long v = std::stol(s, &used, 10);
    if (used != s.size() || v < INT32_MIN || v > INT32_MAX) throw std::invalid_argument(s);
    out = static_cast<int>(v);
    return true;
  }
  catch (const std::exception&)
  {
    why = "expected an integer, got " + describe(n);
    return false;
  }
}

bool convert(const YAML::Node& n, bool& out, std::string& why)
{
  if (n.IsScalar())
  {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") { out = true; return true; }
    if (s == "false" || s == "False" || s == "FALSE") { out = false; return true; }
  }
  why = "expected true or false, got " + describe(n);
  return false;
}

bool convert(const YAML::Node& n, std::string& out, std::string& why)
{
  if (!n.IsScalar()) { why = "expected a string, got " + describe(n); return false; }
  out = n.Scalar();
  return true;
}

bool convert(const YAML::Node& n, std::vector<double>& out, std::string& why)
{
  if (!n.IsSequence()) { why = "expected a list of numbers, got " + describe(n); return false; }
  std::vector<double> v(n.size());
  for (size_t i = 0; i < n.size(); ++i)
  {
    if (!convert(n[i], v[i], why)) { why = "element " + std::to_string(i) + ": " + why; return false; }
  }
  out = v;
  return true;
}

template <size_t N>
bool convert(const YAML::Node& n, std::array<double, N>& out, std::string& why)
{
  std::vector<double> v;
  if (!n.IsSequence())
  {
    why = "expected a list of " + std::to_string(N) + " numbers, got " + describe(n);
    return false;
  }
  if (!convert(n, v, why)) return false;
  if (v.size() != N)
  {
    why = "expected a list of " + std::to_string(N) + " numbers, got " + std::to_string(v.size());
    return false;
  }
  std::copy(v.begin(), v.end(), out.begin());
  return true;
}

bool convert(const YAML::Node& n, Vec2& out, std::string& why)
{
  std::array<double, 2> a{};
  if (!convert(n, a, why)) return false;
  out = Vec2(a[0], a[1]);
  return true;
}

}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& errors)
  : std::runtime_error(joinLines(errors)), errors_(errors)
{
}

YamlReader::YamlReader(YAML::Node node, std::string path, ReadErrors& errors)
  : node_(std::move(node)), path_(std::move(path)), errors_(&errors)
{
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
  {
    errors_->add(path_, "expected a mapping, got " + describe(node_));
    node_ = YAML::Node(YAML::NodeType::Map);
  }
}

std::string YamlReader::keyPath(const std::string& key) const
{
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlReader::has(const std::string& key) const
{
  return node_.IsMap() && node_[key].IsDefined();
}

void YamlReader::error(const std::string& key, const std::string& reason)
{
  errors_->add(keyPath(key), reason);
}

template <class T>
void YamlReader::readKey(const std::string& key, T& value, bool required)
{
  used_.insert(key);
  if (!has(key))
  {
    if (required) error(key, "is required");
    return;
  }
  std::string why;
  if (!convert(node_[key], value, why)) error(key, why);
}

template void YamlReader::readKey(const std::string&, double&, bool);
template void YamlReader::readKey(const std::string&, int&, bool);
template void YamlReader::readKey(const std::string&, bool&, bool);
template void YamlReader::readKey(const std::string&, std::string&, bool);
template void YamlReader::readKey(const std::string&, std::vector<double>&, bool);
template void YamlReader::readKey(const std::string&, std::array<double, 2>&, bool);
template void YamlReader::readKey(const std::string&, std::array<double, 3>&, bool);
template void YamlReader::readKey(const std::string&, Vec2&, bool);

YamlReader YamlReader::child(const std::string& key, bool required)
{
  used_.insert(key);
  if (!has(key))
  {
    if (required) error(key, "is required");
    return YamlReader(YAML::Node(YAML::NodeType::Map), keyPath(key), *errors_);
  }
  return YamlReader(node_[key], keyPath(key), *errors_);
}

std::vector<YamlReader> YamlReader::list(const std::string& key, bool required)
{
  used_.insert(key);
  std::vector<YamlReader> out;
  if (!has(key))
  {
    if (required) error(key, "is required");
    return out;
  }
  YAML::Node seq = node_[key];
  if (!seq.IsSequence())
  {
    error(key, "expected a list, got " + describe(seq));
    return out;
  }
  for (size_t i = 0; i < seq.size(); ++i)
    out.emplace_back(seq[i], keyPath(key) + "[" + std::to_string(i) + "]", *errors_);
  return out;
}

void YamlReader::finish()
{
  if (!node_.IsMap()) return;
  for (const auto& kv : node_)
  {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) error(key, "unknown key");
  }
}

YAML::Node loadFileOrThrow(const std::string& file)
{
  ReadErrors errors{file, {}};
  YAML::Node root = loadFile(file, errors);
  if (!errors.empty()) throw ConfigError(errors.items);
  return root;
}

YAML::Node loadFile(const std::string& file, ReadErrors& errors)
{
  try
  {
    return YAML::LoadFile(file);
  }
  catch (const YAML::BadFile&)
  {
    errors.add("", "cannot open file");
  }
  catch (const YAML::Exception& e)
  {
    errors.add("", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                       std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return YAML::Node();
}

}  // namespace hfr::config
