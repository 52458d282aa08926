#include "core/experiment/method_settings.hpp"

#include <algorithm>

#include "core/experiment/method_table.hpp"

namespace otec {

MethodSettings::MethodSettings(const MethodSettings& other) { *this = other; }

MethodSettings& MethodSettings::operator=(const MethodSettings& other) {
  if (this == &other) return *this;
  std::vector<Entry> copy;
  copy.reserve(other.entries_.size());
  for (const Entry& e : other.entries_) copy.push_back({e.key, e.title, e.values->clone()});
  entries_ = std::move(copy);
  return *this;
}

void MethodSettings::add(const std::string& key, const SectionSpec& spec) {
  const bool present = std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (!present) entries_.push_back({key, spec.title, spec.make()});
}

void MethodSettings::describe(ConfigVisitor& v) {
  for (Entry& e : entries_) {
    SettingsSection& values = *e.values;
    v.section(e.key.c_str(), e.title.c_str(), [&values](ConfigVisitor& s) { values.describe(s); });
  }
}

SettingsSection& MethodSettings::find(const std::string& key) {
  for (Entry& e : entries_) {
    if (e.key == key) return *e.values;
  }
  throw std::logic_error("no method's config section is called '" + key + "'");
}

MethodSettings default_method_settings() {
  MethodSettings settings;
  for (const MethodInfo& m : known_methods()) {
    if (m.settings.make) settings.add(m.section, m.settings);
  }
  return settings;
}

}  // namespace otec
