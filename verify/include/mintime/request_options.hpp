#pragma once
// A command's options as one table over its typed request: each option's name, kind, default and
// one-line doc, and how a value sets its field. The command line's flags and --help and Python's
// keywords and signatures are generated from the table; the request's run validates the values,
// once, under the options' names. A name is snake_case: it is the Python keyword, and with
// dashes and a "--" prefix the flag ("tf_guess", "--tf-guess"). A requirement that mentions
// another option writes it as "{name}", which each front end renders as its own spelling.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "mintime/arm_parameters.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/enum_names.hpp"
#include "mintime/error.hpp"

namespace mintime {

/// What an option takes.
enum class OptionKind {
  Number,      ///< a finite real
  Integer,     ///< a whole number
  Flag,        ///< true or false; on the command line, given or not
  Text,        ///< any text
  File,        ///< the path of a file that exists
  Angle,       ///< radians: a number, or text such as "-pi/3"
  NumberList,  ///< finite reals; on the command line comma-separated
  Choice,      ///< one of the option's choices
};

/// The names of OptionKind (enum_names.hpp): how front ends describe an option's value.
constexpr std::array<EnumName<OptionKind>, 8> enum_names(OptionKind) {
  return {{{OptionKind::Number, "number"},
           {OptionKind::Integer, "integer"},
           {OptionKind::Flag, "flag"},
           {OptionKind::Text, "text"},
           {OptionKind::File, "file"},
           {OptionKind::Angle, "angle"},
           {OptionKind::NumberList, "numbers"},
           {OptionKind::Choice, "choice"}}};
}

/// A value as a front end hands it over: the command line's text, or a Python value.
using OptionValue = std::variant<bool, long long, double, std::string, std::vector<double>>;

/// One option of a request type R.
template <class R>
struct RequestOption {
  std::string name;                  ///< snake_case
  OptionKind kind;
  std::string doc;                   ///< one line, with its unit
  std::vector<std::string> choices;  ///< a Choice's names
  std::string default_text;          ///< the default as --help shows it; empty: none to show
  std::function<void(R&, const OptionValue&)> set;  ///< InvalidInput naming the option for a bad value
  std::string group;                 ///< --help's section; empty: the command's options
};

/// "--tf-guess" for "tf_guess".
std::string option_flag(std::string_view name);

/// How a requirement names another option: "{tf_guess}".
std::string option_reference(std::string_view name);

/// `text` with every "{name}" as the command line's flag (`as_flags`) or as the bare name.
std::string rendered(std::string_view text, bool as_flags);

/// `error` with its field (an option's name, or text with references) and its requirement rendered.
InvalidInput rendered(const InvalidInput& error, bool as_flags);

/// Conversions of a value to an option's field type; each throws InvalidInput naming `name`.
namespace option_value {
/// A value as a message shows it: text quoted, a list in brackets.
std::string shown(const OptionValue& value);
/// A finite number (a number, or text that is one).
double number(const std::string& name, const OptionValue& value);
/// A whole number (an integer, an integral double, or text of digits).
long long integer(const std::string& name, const OptionValue& value);
/// true or false.
bool flag(const std::string& name, const OptionValue& value);
/// Text (not a number or a list).
std::string text(const std::string& name, const OptionValue& value);
/// Radians: a finite number, or text parse_angle reads.
double angle(const std::string& name, const OptionValue& value);
/// Finite numbers: a list, one number, or text "1,0.5,2".
std::vector<double> numbers(const std::string& name, const OptionValue& value);

/// A seed: a whole number from 0 to 2^64 - 1 (text of digits reaches past long long's).
std::uint64_t seed(const std::string& name, const OptionValue& value);

/// Text that is one of `choices`.
std::string one_of(const std::string& name, const OptionValue& value, const std::vector<std::string>& choices);

/// One of E's names.
template <NamedEnum E>
E choice(const std::string& name, const OptionValue& value) {
  return *parse_enum<E>(one_of(name, value, enum_name_list<E>()));
}
}  // namespace option_value

/// Builders of table entries: `field` is a generic accessor, [](auto& r) -> auto& { return r.x; },
/// and the default shown is the field's in a default-constructed R unless given.
namespace options {
template <class R>
const R& defaults() {
  static const R request{};
  return request;
}

/// A finite number.
template <class R, class Field>
RequestOption<R> number(std::string name, std::string doc, Field field) {
  RequestOption<R> o{name, OptionKind::Number, std::move(doc), {}, format_value(field(defaults<R>())), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::number(name, v); };
  return o;
}

/// A whole number within its field's type.
template <class R, class Field>
RequestOption<R> integer(std::string name, std::string doc, Field field) {
  RequestOption<R> o{name, OptionKind::Integer, std::move(doc), {}, std::to_string(field(defaults<R>())), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) {
    using Integer = std::decay_t<decltype(field(r))>;
    const long long given = option_value::integer(name, v);
    const bool fits = std::is_signed_v<Integer> ? given >= static_cast<long long>(std::numeric_limits<Integer>::min()) &&
                                                      given <= static_cast<long long>(std::numeric_limits<Integer>::max())
                                                : given >= 0 && static_cast<unsigned long long>(given) <=
                                                                    std::numeric_limits<Integer>::max();
    if (!fits)
      throw InvalidInput(name, std::to_string(given),
                         "must be between " + std::to_string(std::numeric_limits<Integer>::min()) + " and " +
                             std::to_string(std::numeric_limits<Integer>::max()));
    field(r) = static_cast<Integer>(given);
  };
  return o;
}

/// A seed of random draws, from 0 to 2^64 - 1.
template <class R, class Field>
RequestOption<R> seed(std::string name, std::string doc, Field field) {
  RequestOption<R> o{name, OptionKind::Integer, std::move(doc), {}, std::to_string(field(defaults<R>())), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::seed(name, v); };
  return o;
}

/// Radians, a number or a multiple of pi.
template <class R, class Field>
RequestOption<R> angle(std::string name, std::string doc, std::string default_text, Field field) {
  RequestOption<R> o{name, OptionKind::Angle, std::move(doc), {}, std::move(default_text), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::angle(name, v); };
  return o;
}

/// One of E's names.
template <class R, NamedEnum E, class Field>
RequestOption<R> choice(std::string name, std::string doc, Field field) {
  RequestOption<R> o{name, OptionKind::Choice, std::move(doc), enum_name_list<E>(),
                     std::string(enum_name(field(defaults<R>()))), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::choice<E>(name, v); };
  return o;
}

/// `option` with no default shown (one that, unless given, follows another option).
template <class R>
RequestOption<R> without_default(RequestOption<R> option) {
  option.default_text.clear();
  return option;
}

/// Text, `default_text` shown as its default (empty: none).
template <class R, class Field>
RequestOption<R> text(std::string name, std::string doc, std::string default_text, Field field) {
  RequestOption<R> o{name, OptionKind::Text, std::move(doc), {}, std::move(default_text), {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::text(name, v); };
  return o;
}

/// True or false.
template <class R, class Field>
RequestOption<R> flag(std::string name, std::string doc, Field field) {
  RequestOption<R> o{name, OptionKind::Flag, std::move(doc), {}, "", {}, {}};
  o.set = [name, field](R& r, const OptionValue& v) { field(r) = option_value::flag(name, v); };
  return o;
}

/// m1, m2, l1, l2, g and theta{1,2}_{start,target} (the paper's by default): the arm and its start
/// and target, where `arm`, `start` and `target` are accessors as a field is.
template <class R, class Arm, class Start, class Target>
std::vector<RequestOption<R>> arm_case(Arm arm, Start start, Target target) {
  const char* const angle_doc = "rad, a number or a multiple of pi such as -pi/3";
  return {
      number<R>("m1", "mass at the elbow, kg", [arm](auto& r) -> auto& { return arm(r).m1; }),
      number<R>("m2", "mass at the end effector, kg", [arm](auto& r) -> auto& { return arm(r).m2; }),
      number<R>("l1", "length of link 1, m", [arm](auto& r) -> auto& { return arm(r).l1; }),
      number<R>("l2", "length of link 2, m", [arm](auto& r) -> auto& { return arm(r).l2; }),
      number<R>("g", "gravity, m/s^2 (0: horizontal arm)", [arm](auto& r) -> auto& { return arm(r).g; }),
      angle<R>("theta1_start", angle_doc, "-pi/3", [start](auto& r) -> auto& { return start(r)(0); }),
      angle<R>("theta2_start", angle_doc, "pi/2", [start](auto& r) -> auto& { return start(r)(1); }),
      angle<R>("theta1_target", angle_doc, "pi/2", [target](auto& r) -> auto& { return target(r)(0); }),
      angle<R>("theta2_target", angle_doc, "-pi/2", [target](auto& r) -> auto& { return target(r)(1); }),
  };
}
}  // namespace options

/// The arm's physical scales, under the options' names m1, m2, l1, l2 and g (InvalidInput):
/// outside them a simulation or a solve loses its precision or never ends (masses of 1e-30 kg ran
/// the arm's collocation for ever).
void require_arm_scales(const ArmParameters& arm);

/// The joints' start and target angles within ±1e3 rad, under the options' names
/// theta{1,2}_{start,target} (InvalidInput).
void require_angle_scales(const Eigen::Vector2d& start, const Eigen::Vector2d& target);

/// The bounds on v (or u) within ±1e6 under the options' names v_min and v_max (InvalidInput):
/// the times derived from them (a run's horizon, its samples) stay finite.
void require_acceleration_scales(const ControlBounds& bounds);

/// The parts of a table as one, in order.
template <class R>
std::vector<RequestOption<R>> joined(std::initializer_list<std::vector<RequestOption<R>>> parts) {
  std::vector<RequestOption<R>> table;
  for (const std::vector<RequestOption<R>>& part : parts) table.insert(table.end(), part.begin(), part.end());
  return table;
}

/// One row of options_markdown: the option's flag and keyword, what it takes, its default, its doc.
std::string options_markdown_row(const std::string& name, OptionKind kind, const std::vector<std::string>& choices,
                                 const std::string& default_text, const std::string& doc);

/// The options of `table` as a Markdown table (`mintime COMMAND --list-options`; docs/options.md).
template <class R>
std::string options_markdown(const std::vector<RequestOption<R>>& table) {
  std::string out = "| option (Python keyword) | takes | default | description |\n|---|---|---|---|\n";
  for (const RequestOption<R>& o : table) out += options_markdown_row(o.name, o.kind, o.choices, o.default_text, o.doc);
  return out;
}

/// The option named `name` of `table`; InvalidInput naming it when there is none.
template <class R>
const RequestOption<R>& find_option(const std::vector<RequestOption<R>>& table, const std::string& name,
                                    const std::string& command) {
  for (const RequestOption<R>& o : table)
    if (o.name == name) return o;
  throw InvalidInput(name, "given", "is not an option of " + command);
}

/// InvalidInput naming option `name` when `value` is text with a NUL character in it, which a file
/// name or a choice would silently cut there.
void refuse_nul(const std::string& name, const OptionValue& value);

/// Sets option `name` of `request` (whose `given` lists the options set, in order) to `value`;
/// InvalidInput naming the option (an unknown name, a value of the wrong kind, text with a NUL).
template <class R>
void set_option(const std::vector<RequestOption<R>>& table, R& request, const std::string& name,
                const OptionValue& value, const std::string& command) {
  const RequestOption<R>& option = find_option(table, name, command);
  refuse_nul(name, value);
  option.set(request, value);
  request.given.push_back(name);
}

/// Whether a front end set option `name` of `request`.
template <class R>
bool is_given(const R& request, std::string_view name) {
  return std::find(request.given.begin(), request.given.end(), name) != request.given.end();
}

}  // namespace mintime
