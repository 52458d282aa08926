#pragma once
// The config sections of the continual-learning methods. A method's settings are a struct in
// its own header in core/cl/ (its keys, defaults and describe()); its table entry names the
// struct (`.settings = method_section<EmaConfig>(title)`), and Config holds all of them in one
// MethodSettings, built from the table in its order. So a new method adds no Config member and
// no section line; the run reads its settings with `settings<EmaConfig>(config, "ema")`.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/config_schema.hpp"

namespace otec {

struct Config;

// One section's values, of the method's own settings type.
class SettingsSection {
 public:
  virtual ~SettingsSection() = default;
  virtual std::unique_ptr<SettingsSection> clone() const = 0;
  virtual void describe(ConfigVisitor& v) = 0;

 protected:
  SettingsSection() = default;
  SettingsSection(const SettingsSection&) = default;
  SettingsSection& operator=(const SettingsSection&) = default;
};

// describe(v, settings) of the settings type's own header, found by argument-dependent lookup
// where the section is instantiated (a member function called describe would hide it).
template <typename Settings>
void describe_settings(ConfigVisitor& v, Settings& settings) {
  describe(v, settings);
}

template <typename Settings>
class TypedSection final : public SettingsSection {
 public:
  std::unique_ptr<SettingsSection> clone() const override { return std::make_unique<TypedSection>(*this); }
  void describe(ConfigVisitor& v) override { describe_settings(v, value); }
  Settings value{};
};

// What a table entry says of its section: the title docs/configuration.md gives it, and its defaults.
struct SectionSpec {
  std::string title;
  std::function<std::unique_ptr<SettingsSection>()> make;
};

template <typename Settings>
SectionSpec method_section(std::string title) {
  return {std::move(title), [] { return std::make_unique<TypedSection<Settings>>(); }};
}

class MethodSettings {
 public:
  MethodSettings() = default;
  MethodSettings(const MethodSettings& other);
  MethodSettings& operator=(const MethodSettings& other);
  MethodSettings(MethodSettings&&) = default;
  MethodSettings& operator=(MethodSettings&&) = default;
  ~MethodSettings() = default;

  // Appends `key` with its defaults, unless a section of that key is there already (ppo_ewc
  // and sac_ewc share `ewc`).
  void add(const std::string& key, const SectionSpec& spec);
  // Each section, in the order added, as a config section.
  void describe(ConfigVisitor& v);

  template <typename Settings>
  Settings& get(const std::string& key) {
    auto* typed = dynamic_cast<TypedSection<Settings>*>(&find(key));
    if (typed == nullptr) throw std::logic_error("config section '" + key + "' is of another settings type");
    return typed->value;
  }
  template <typename Settings>
  const Settings& get(const std::string& key) const {
    return const_cast<MethodSettings*>(this)->get<Settings>(key);
  }

 private:
  struct Entry {
    std::string key, title;
    std::unique_ptr<SettingsSection> values;
  };
  SettingsSection& find(const std::string& key);
  std::vector<Entry> entries_;
};

// Every method section of the method table, at its defaults (what a default Config holds).
MethodSettings default_method_settings();

}  // namespace otec
