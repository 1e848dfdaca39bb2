// What a task's requirement or a step's claim can test: a parameter of the lab state
// (core/params.h) or a value of the readout at the picked point. The readout keys are listed
// here, and only here; the parser validates keys against this list and check.cpp reads values
// through it. lessons/FORMAT.md documents each one. In the compare view each readout key has one
// for each half too, readout.left.KEY and readout.right.KEY (the first and the last band), and, for
// the shading in three bands, readout.flat.KEY, readout.gouraud.KEY and readout.phong.KEY, made
// from the same list.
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
// (in the compare view, that of the band the pick is in, with the GPU's pixel when a frame was drawn)
// and, in the compare view, each band's at the same point.
struct PickReadouts {
    Readout pick;
    int pick_band = 0;
    std::vector<Readout> bands;  // by band; empty with the compare view off

    PickReadouts() = default;
    PickReadouts(Readout at_pick, int band, std::vector<Readout> by_band)
        : pick(std::move(at_pick)), pick_band(band), bands(std::move(by_band)) {}
    // pick for the pick's band (with its GPU pixel), the band's own readout for another.
    const Readout& of(int band) const;
};

// readout.hit, the dot products and S, the two "faces away" flags, then the angles, each vector's
// components, the lengths, the point, the light and the eye, the terms, the colours, the normal's
// error and the cost table's totals.
const std::vector<ReadoutKey>& readout_keys();

// "a parameter name (see `shadelab params`) or a readout key (lessons/FORMAT.md): readout.hit, ..."
std::string check_keys_accepted();
// Every key a requirement accepts: the parameter names, the readout keys, then each half's and each
// of the three shading bands'.
std::vector<std::string> check_key_names();
// For a key find() does not know, what to write instead, to open the parenthesis of a message:
// "did you mean 'readout.left.n_dot_l'? ", "there is no half or band 'middle': readout.left.n_dot_l, ...
// or readout.phong.n_dot_l? ", or "".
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
    // A band's key reads that band's readout, with the state of the band (band_state).
    std::optional<std::string> current_text(const LabState& state, const PickReadouts& readouts) const;
    // Precondition: is_number().
    std::optional<float> current_number(const LabState& state, const PickReadouts& readouts) const;
    // "nothing picked", "the eye is at infinity in clip space", "the compare view is off", ...
    std::string undefined_reason(const LabState& state, const PickReadouts& readouts) const;

private:
    explicit CheckKey(const Param* param) : name_(param->name), param_(param) {}
    CheckKey(const ReadoutKey* readout, std::string name, std::optional<int> band_word)
        : name_(std::move(name)), readout_(readout), band_word_(band_word) {}

    // The band a band's key reads in this state, nullopt where the state has no such band.
    std::optional<int> band(const LabState& state) const;
    // The readout a readout key reads: its band's, or the pick's.
    const Readout& source(const LabState& state, const PickReadouts& readouts) const;
    // Whether the readout value is there: not without a pick, nor a band's where there is no such band.
    bool defined(const LabState& state, const PickReadouts& readouts) const;

    std::string name_;
    const Param* param_ = nullptr;
    const ReadoutKey* readout_ = nullptr;
    std::optional<int> band_word_;  // readout.WORD.KEY: an index into check_keys.cpp's kBandWords
};

}  // namespace shadelab
