// What a task's requirement or a step's claim can test: a parameter of the lab state
// (core/params.h) or a value of the readout at the picked point. The readout keys are listed
// here, and only here; the parser validates keys against this list and check.cpp reads values
// through it. lessons/FORMAT.md documents each one. In the compare view each readout key has one
// for each half too, readout.left.KEY and readout.right.KEY, made from the same list.
#pragma once
#include "core/compare.h"
#include "core/params.h"
#include "core/picking.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shadelab {

// nullopt where the value does not exist at this pick (the eye in clip space, no GPU pixel).
using ReadoutNumber = std::function<std::optional<float>(const Readout&)>;
using ReadoutFlag = std::function<bool(const Readout&)>;
// A number of the state alone, defined with or without a pick (the cost table's totals).
using StateNumber = std::function<float(const LabState&)>;

struct ReadoutKey {
    std::string name;     // "readout.n_dot_l"
    std::string meaning;  // one line
    std::variant<ReadoutNumber, ReadoutFlag, StateNumber> get;
    float min = 0.0f;  // numbers: the range the value lies in
    float max = 0.0f;
    std::string undefined_when;  // numbers that can be missing at a pick: when (else empty)
    bool needs_gpu = false;      // the GPU's pixel: only a frame drawn with GL has it
};

// The readouts a requirement reads, made by whoever drew or computed the frame: the one at the pick
// (in the compare view, that of the half the pick is in, with the GPU's pixel when a frame was drawn)
// and, in the compare view, the other half's at the same point (hit false without it).
struct PickReadouts {
    Readout pick;
    Half pick_half = Half::Right;
    Readout other;
    const Readout& of(Half half) const { return half == pick_half ? pick : other; }
};

// readout.hit, the dot products and S, the two "faces away" flags, then the angles, each vector's
// components, the lengths, the point, the light and the eye, the terms, the colours, the normal's
// error and the cost table's totals.
const std::vector<ReadoutKey>& readout_keys();

// "a parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, ..."
std::string check_keys_accepted();
// Every key a requirement accepts: the parameter names, the readout keys, then each half's.
std::vector<std::string> check_key_names();
// For a key find() does not know, what to write instead, to open the parenthesis of a message:
// "did you mean 'readout.left.n_dot_l'? ", "there is no half 'middle': readout.left.n_dot_l or
// readout.right.n_dot_l? ", or "".
std::string check_key_suggestion(std::string_view name);

// A requirement's key, resolved to its parameter or readout value.
class CheckKey {
public:
    static std::optional<CheckKey> find(std::string_view name);

    const std::string& name() const;
    bool is_number() const;      // min/max apply: number and integer parameters, number readouts
    bool allows_equals() const;  // all but non-integer numbers, which are compared with min/max
    bool needs_gpu() const;      // a readout value that only a frame drawn with GL has
    float min() const;           // the range of a number
    float max() const;

    // The text form of a value for this key ("on" for "true", "blinn-phong", "64"), or nullopt
    // when it is not accepted (accepted() says what is).
    std::optional<std::string> text_form(std::string_view text) const;
    std::string accepted() const;

    // The current value; nullopt for a readout value that is undefined (undefined_reason says why).
    // A half's key reads that half's readout, with the state of the half (half_state).
    std::optional<std::string> current_text(const LabState& state, const PickReadouts& readouts) const;
    // Precondition: is_number().
    std::optional<float> current_number(const LabState& state, const PickReadouts& readouts) const;
    // "nothing picked", "the eye is at infinity in clip space", "the compare view is off", ...
    std::string undefined_reason(const LabState& state, const PickReadouts& readouts) const;

private:
    explicit CheckKey(const Param* param) : name_(param->name), param_(param) {}
    CheckKey(const ReadoutKey* readout, std::string name, std::optional<Half> half)
        : name_(std::move(name)), readout_(readout), half_(half) {}

    // The readout a readout key reads: its half's, or the pick's.
    const Readout& source(const PickReadouts& readouts) const;
    // Whether the readout value is there: not without a pick, nor a half's without the compare view.
    bool defined(const LabState& state, const PickReadouts& readouts) const;

    std::string name_;
    const Param* param_ = nullptr;
    const ReadoutKey* readout_ = nullptr;
    std::optional<Half> half_;  // readout.left.KEY, readout.right.KEY
};

}  // namespace shadelab
