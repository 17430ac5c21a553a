#include <go2_params/yaml_param_source.h>

#include <stdexcept>

namespace go2_params {
namespace {

std::vector<std::string> split(const std::string& name) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : name) {
    if (c == '/') {
      if (!cur.empty())
        parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty())
    parts.push_back(cur);
  return parts;
}

// The list index `part` names, or SIZE_MAX when it is not a decimal number.
std::size_t indexOf(const std::string& part) {
  if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
    return static_cast<std::size_t>(-1);
  return static_cast<std::size_t>(std::stoul(part));
}

void mergeInto(YAML::Node dst, const YAML::Node& src) {
  for (const auto& kv : src) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && dst[key] && dst[key].IsMap()) {
      mergeInto(dst[key], kv.second);
    } else {
      dst[key] = YAML::Clone(kv.second);
    }
  }
}

std::string joined(const std::vector<std::string>& parts, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i)
    out += (i ? "/" : "") + parts[i];
  return out;
}

}  // namespace

YamlParamSource::YamlParamSource(YAML::Node root, std::string origin)
    : root_(std::move(root)), origin_(std::move(origin)) {
  if (!root_ || root_.IsNull())
    root_ = YAML::Node(YAML::NodeType::Map);
  if (!root_.IsMap())
    throw std::invalid_argument(origin_ + ": the document must be a map of parameters");
}

YamlParamSource YamlParamSource::fromFile(const std::string& path) {
  try {
    return YamlParamSource(YAML::LoadFile(path), path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void YamlParamSource::noteRead(const std::string& name, bool listed) const {
  const std::string key = joined(split(name), split(name).size());
  std::lock_guard<std::mutex> lock(reads_->mutex);
  (listed ? reads_->listed : reads_->looked_up).insert(key);
}

bool YamlParamSource::wasRead(const std::string& name) const {
  const std::vector<std::string> parts = split(name);
  std::lock_guard<std::mutex> lock(reads_->mutex);
  if (reads_->looked_up.count(joined(parts, parts.size())))
    return true;
  for (std::size_t n = 0; n < parts.size(); ++n) {  // under a map or list read as a whole
    if (reads_->listed.count(joined(parts, n)))
      return true;
  }
  return false;
}

YAML::Node YamlParamSource::find(const std::string& name) const {
  noteRead(name, false);
  // reset() rebinds the handle; operator= would overwrite the node it refers to.
  YAML::Node node;
  node.reset(root_);
  for (const std::string& part : split(name)) {
    if (node.IsSequence()) {  // a list element by its index
      const std::size_t i = indexOf(part);
      if (i >= node.size())
        return YAML::Node();
      node.reset(static_cast<const YAML::Node&>(node)[i]);
      continue;
    }
    if (!node.IsMap())
      return YAML::Node();
    const YAML::Node next = static_cast<const YAML::Node&>(node)[part];
    if (!next)
      return YAML::Node();
    node.reset(next);
  }
  return node;
}

std::string YamlParamSource::fullName(const std::string& name) const {
  return origin_ + ": " + name;
}

bool YamlParamSource::has(const std::string& name) const {
  const YAML::Node n = find(name);
  return n && !n.IsNull();
}

std::vector<std::string> YamlParamSource::keys(const std::string& name) const {
  std::vector<std::string> out;
  noteRead(name, true);
  const YAML::Node n = name.empty() ? root_ : find(name);
  if (n && n.IsMap()) {
    for (const auto& kv : n)
      out.push_back(kv.first.as<std::string>());
  } else if (n && n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(std::to_string(i));
  }
  return out;
}

#define GO2_PARAMS_YAML_GET(TYPE, WHAT)                                              \
  const YAML::Node n = find(name);                                                   \
  if (!n || n.IsNull())                                                              \
    return false;                                                                    \
  try {                                                                              \
    if (!n.IsScalar())                                                               \
      throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");                \
    value = n.as<TYPE>();                                                            \
  } catch (const YAML::Exception&) {                                                 \
    throw std::invalid_argument("parameter '" + fullName(name) + "' must be " WHAT); \
  }                                                                                  \
  return true;

bool YamlParamSource::getDouble(const std::string& name, double& value) const {
  GO2_PARAMS_YAML_GET(double, "a number")
}
bool YamlParamSource::getInt(const std::string& name, int& value) const {
  GO2_PARAMS_YAML_GET(int, "an integer")
}
bool YamlParamSource::getBool(const std::string& name, bool& value) const {
  GO2_PARAMS_YAML_GET(bool, "a bool")
}
bool YamlParamSource::getString(const std::string& name, std::string& value) const {
  GO2_PARAMS_YAML_GET(std::string, "a string")
}
#undef GO2_PARAMS_YAML_GET

bool YamlParamSource::getDoubleList(const std::string& name, std::vector<double>& value) const {
  const YAML::Node n = find(name);
  if (!n || n.IsNull())
    return false;
  if (!n.IsSequence())
    throw std::invalid_argument("parameter '" + fullName(name) + "' must be a list of numbers");
  std::vector<double> out;
  for (const auto& e : n) {
    try {
      out.push_back(e.as<double>());
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("parameter '" + fullName(name) + "' must be a list of numbers");
    }
  }
  value = out;
  return true;
}

void YamlParamSource::merge(const YAML::Node& other) {
  if (other && other.IsMap())
    mergeInto(root_, other);
}

}  // namespace go2_params
