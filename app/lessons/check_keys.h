// What a task's requirement can test: a parameter of the lab state (core/params.h) or a value of
// the readout at the picked point. The readout keys are listed here, and only here; the parser
// validates requirement keys against this list and check.cpp reads values through it.
#pragma once
#include "core/params.h"
#include "core/picking.h"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shadelab {

using ReadoutNumber = float (*)(const Readout&);
using ReadoutFlag = bool (*)(const Readout&);

struct ReadoutKey {
    std::string name;     // "readout.n_dot_l"
    std::string meaning;  // one line
    std::variant<ReadoutNumber, ReadoutFlag> get;
    float min = 0.0f;  // numbers: the range the value lies in
    float max = 0.0f;
};

// readout.hit, readout.n_dot_l, readout.r_dot_v, readout.n_dot_h, readout.specular_factor,
// readout.faces_away_from_light, readout.faces_away_from_viewer.
const std::vector<ReadoutKey>& readout_keys();

// "a parameter name (see `shadelab params`) or one of readout.hit, readout.n_dot_l, ..."
std::string check_keys_accepted();
// Every key a requirement accepts: the parameter names, then the readout keys.
std::vector<std::string> check_key_names();

// A requirement's key, resolved to its parameter or readout value.
class CheckKey {
public:
    static std::optional<CheckKey> find(std::string_view name);

    const std::string& name() const;
    bool is_number() const;      // min/max apply: number and integer parameters, number readouts
    bool allows_equals() const;  // all but non-integer numbers, which are compared with min/max
    float min() const;           // the range of a number
    float max() const;

    // The text form of a value for this key ("on" for "true", "blinn-phong", "64"), or nullopt
    // when it is not accepted (accepted() says what is).
    std::optional<std::string> text_form(std::string_view text) const;
    std::string accepted() const;

    // The current value; nullopt for a readout value (other than readout.hit) with nothing picked.
    std::optional<std::string> current_text(const LabState& state, const Readout& readout) const;
    // Precondition: is_number().
    std::optional<float> current_number(const LabState& state, const Readout& readout) const;

private:
    explicit CheckKey(const Param* param) : param_(param) {}
    explicit CheckKey(const ReadoutKey* readout) : readout_(readout) {}
    bool undefined(const Readout& readout) const;

    const Param* param_ = nullptr;
    const ReadoutKey* readout_ = nullptr;
};

}  // namespace shadelab
