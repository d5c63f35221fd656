#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "planners/api/params.h"

namespace povbench {

// The parameter table of a planner's config struct `C`: each parameter's
// name, kind, range or choices and doc, bound to the member that holds it.
// Declared once, next to the struct; the ParamSpecs the registry lists, the
// JSON -> config and config -> JSON conversions and the range checks of
// C::Validate() all come from it. Defaults live only in C's default member
// initialisers (Specs() reads them off a default-constructed C).
template <typename C>
class ConfigTable {
 public:
  struct Field {
    ParamSpec spec;  // Its default is filled in by Specs().
    std::function<nlohmann::json(const C&)> get;
    // Takes a value already checked by CheckParam.
    std::function<void(C&, const nlohmann::json&)> set;
  };

  ConfigTable& Number(std::string name, double C::*m, double lo, double hi,
                      std::string doc) {
    return Add(ParamSpec::Number(std::move(name), 0.0, lo, hi, std::move(doc)),
               m);
  }
  ConfigTable& Integer(std::string name, int C::*m, int lo, int hi,
                       std::string doc) {
    return Add(ParamSpec::Integer(std::move(name), 0, lo, hi, std::move(doc)),
               m);
  }
  ConfigTable& Boolean(std::string name, bool C::*m, std::string doc) {
    return Add(ParamSpec::Boolean(std::move(name), false, std::move(doc)), m);
  }
  // A comma-separated list of names out of `known`, held as written.
  ConfigTable& List(std::string name, std::string C::*m,
                    std::vector<std::string> known, std::string doc) {
    return Add(
        ParamSpec::List(std::move(name), "", std::move(known), std::move(doc)),
        m);
  }
  // A choice among named values of an enum (or any comparable type).
  template <typename E>
  ConfigTable& Choice(std::string name, E C::*m,
                      std::vector<std::pair<std::string, E>> options,
                      std::string doc) {
    std::vector<std::string> names;
    for (const auto& [n, e] : options) {
      names.push_back(n);
    }
    Field f{
        ParamSpec::Choice(std::move(name), std::move(names), std::move(doc)),
        [m, options](const C& c) -> nlohmann::json {
          for (const auto& [n, e] : options) {
            if (c.*m == e) {
              return n;
            }
          }
          return nullptr;  // Not a declared option: CheckParam fails.
        },
        [m, options](C& c, const nlohmann::json& v) {
          for (const auto& [n, e] : options) {
            if (v == n) {
              c.*m = e;
            }
          }
        }};
    fields_.push_back(std::move(f));
    return *this;
  }
  // Every field of `inner`, a fragment shared by several configs, bound
  // through the member `m` that holds it.
  template <typename Inner>
  ConfigTable& Include(Inner C::*m, const ConfigTable<Inner>& inner) {
    for (const auto& f : inner.fields()) {
      fields_.push_back(
          {f.spec, [m, get = f.get](const C& c) { return get(c.*m); },
           [m, set = f.set](C& c, const nlohmann::json& v) { set(c.*m, v); }});
    }
    return *this;
  }
  // A rule between two fields that each field's own range cannot say
  // (lambda_stop nearer than lambda0): Check() refuses a config for which
  // `holds` is false with one ParamError naming `name`, whose problem
  // names `other` and both values (Drake's ValidateOrThrow, jointly).
  template <typename A, typename B>
  ConfigTable& Requires(std::string name, A C::*a, std::string other, B C::*b,
                        std::function<bool(const A&, const B&)> holds,
                        std::string relation) {
    joint_.push_back({[=](const C& c) {
      if (!holds(c.*a, c.*b)) {
        throw ParamError(name, relation + " " + other + " (" + name + " = " +
                                   nlohmann::json(c.*a).dump() + ", " + other +
                                   " = " + nlohmann::json(c.*b).dump() + ")");
      }
    }});
    return *this;
  }
  // Marks the last field declared as one added after reports began
  // echoing parameters (ParamSpec::echo_default).
  ConfigTable& EchoOnlyWhenSet() {
    fields_.back().spec.echo_default = false;
    return *this;
  }

  const std::vector<Field>& fields() const { return fields_; }

  // The specs, with `defaults`' values as their defaults.
  std::vector<ParamSpec> Specs(const C& defaults = C{}) const {
    std::vector<ParamSpec> out;
    for (const Field& f : fields_) {
      ParamSpec s = f.spec;
      const nlohmann::json v = f.get(defaults);
      if (v.is_string()) {
        s.default_string = v.get<std::string>();
      } else if (v.is_boolean()) {
        s.default_value = v.get<bool>() ? 1.0 : 0.0;
      } else {
        s.default_value = v.get<double>();
      }
      out.push_back(std::move(s));
    }
    return out;
  }

  nlohmann::json ToJson(const C& c) const {
    nlohmann::json out = nlohmann::json::object();
    for (const Field& f : fields_) {
      out[f.spec.name] = f.get(c);
    }
    return out;
  }

  // A default-constructed C with the values of `given` (an object of name:
  // value, some or all of the table's). Throws ParamError naming the first
  // unknown name or bad value.
  C FromJson(const nlohmann::json& given) const {
    C c{};
    if (given.is_null()) {
      return c;
    }
    if (!given.is_object()) {
      throw ParamError("", "parameters must be an object");
    }
    for (auto it = given.begin(); it != given.end(); ++it) {
      const Field* field = Find(it.key());
      if (field == nullptr) {
        throw ParamError(it.key(), "unknown parameter");
      }
      field->set(c, CheckParam(field->spec, it.value()));
    }
    return c;
  }

  // Throws ParamError naming the first field whose value is out of its
  // range or not among its choices.
  void Check(const C& c) const {
    for (const Field& f : fields_) {
      CheckParam(f.spec, f.get(c));
    }
    for (const Joint& j : joint_) {
      j.check(c);
    }
  }

 private:
  template <typename T>
  ConfigTable& Add(ParamSpec spec, T C::*m) {
    fields_.push_back(
        {std::move(spec), [m](const C& c) -> nlohmann::json { return c.*m; },
         [m](C& c, const nlohmann::json& v) { c.*m = v.get<T>(); }});
    return *this;
  }

  const Field* Find(const std::string& name) const {
    for (const Field& f : fields_) {
      if (f.spec.name == name) {
        return &f;
      }
    }
    return nullptr;
  }

  struct Joint {
    std::function<void(const C&)> check;  // Throws ParamError.
  };

  std::vector<Field> fields_;
  std::vector<Joint> joint_;
};

}  // namespace povbench
