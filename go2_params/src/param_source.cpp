#include <go2_params/param_source.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace go2_params {

std::unique_ptr<ParamSource> ParamSource::sub(const std::string& ns) const {
  return std::make_unique<PrefixedParamSource>(*this, ns);
}

PrefixedParamSource::PrefixedParamSource(const ParamSource& parent, std::string ns)
    : parent_(parent), ns_(std::move(ns)) {
  while (!ns_.empty() && ns_.back() == '/')
    ns_.pop_back();
}

std::string PrefixedParamSource::join(const std::string& name) const {
  if (ns_.empty())
    return name;
  if (name.empty())
    return ns_;
  return ns_ + "/" + name;
}

bool PrefixedParamSource::getDouble(const std::string& n, double& v) const {
  return parent_.getDouble(join(n), v);
}
bool PrefixedParamSource::getInt(const std::string& n, int& v) const {
  return parent_.getInt(join(n), v);
}
bool PrefixedParamSource::getBool(const std::string& n, bool& v) const {
  return parent_.getBool(join(n), v);
}
bool PrefixedParamSource::getString(const std::string& n, std::string& v) const {
  return parent_.getString(join(n), v);
}
bool PrefixedParamSource::getDoubleList(const std::string& n, std::vector<double>& v) const {
  return parent_.getDoubleList(join(n), v);
}
bool PrefixedParamSource::has(const std::string& n) const {
  return parent_.has(join(n));
}
std::vector<std::string> PrefixedParamSource::keys(const std::string& n) const {
  return parent_.keys(join(n));
}
std::string PrefixedParamSource::fullName(const std::string& n) const {
  return parent_.fullName(join(n));
}

void fail(const ParamSource& s, const std::string& name, const std::string& value,
          const std::string& reason) {
  throw std::invalid_argument("parameter '" + s.fullName(name) + "' = " + value + ": " + reason);
}

namespace {
template <typename T>
std::string str(T v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

void readInRange(const ParamSource& s, const std::string& name, double& value, double lo,
                 double hi) {
  s.getDouble(name, value);
  if (!std::isfinite(value) || value < lo || value > hi) {
    fail(s, name, str(value), "must be finite and in [" + str(lo) + ", " + str(hi) + "]");
  }
}

void readInRange(const ParamSource& s, const std::string& name, int& value, int lo, int hi) {
  s.getInt(name, value);
  if (value < lo || value > hi)
    fail(s, name, str(value), "must be in [" + str(lo) + ", " + str(hi) + "]");
}

void readPositive(const ParamSource& s, const std::string& name, double& value) {
  s.getDouble(name, value);
  if (!std::isfinite(value) || value <= 0.0)
    fail(s, name, str(value), "must be finite and > 0");
}

void readNonNegative(const ParamSource& s, const std::string& name, double& value) {
  s.getDouble(name, value);
  if (!std::isfinite(value) || value < 0.0)
    fail(s, name, str(value), "must be finite and >= 0");
}

void readBool(const ParamSource& s, const std::string& name, bool& value) {
  s.getBool(name, value);
}

void readNonEmpty(const ParamSource& s, const std::string& name, std::string& value) {
  s.getString(name, value);
  if (value.empty())
    fail(s, name, "''", "must not be empty");
}

}  // namespace go2_params
