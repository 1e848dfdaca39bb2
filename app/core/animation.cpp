#include "core/animation.h"

#include "core/camera_control.h"
#include "core/message_text.h"
#include "core/params.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

bool numeric(const Param& p) {
    return p.type == ParamType::Float || p.type == ParamType::Int || p.type == ParamType::Vec3 ||
           p.type == ParamType::Color;
}

// The assignment that gives p the value v (every component of a vector or colour).
std::string assignment(const Param& p, float v) {
    if (p.type == ParamType::Int) return p.name + "=" + std::to_string(int(std::lround(v)));
    const std::string number = format_float(v);
    if (p.type == ParamType::Float) return p.name + "=" + number;
    return p.name + "=" + number + "," + number + "," + number;
}

// The parameter named before '=' in text, with the rest in value; nullopt and error otherwise.
const Param* split_key(std::string_view text, std::string_view form, std::string& value, std::string& error) {
    const auto equals = text.find('=');
    if (equals == std::string_view::npos) {
        error = "expected " + std::string(form);
        return nullptr;
    }
    const std::string key(trim(text.substr(0, equals)));
    value = std::string(trim(text.substr(equals + 1)));
    const Param* p = find_param(key);
    if (!p) error = "unknown key " + in_quotes(key) + " (shadelab params lists them)";
    return p;
}

}  // namespace

std::optional<Animation> parse_sweep(std::string_view text, bool logarithmic, std::string& error) {
    std::string value;
    const Param* p = split_key(text, "KEY=FROM..TO, e.g. blinn_exponent=1..256", value, error);
    if (!p) return std::nullopt;
    if (!numeric(*p)) {
        error = "cannot sweep " + in_quotes(p->name) + ": it is a " + p->type_name() + " (" + p->accepted() +
                "); a sweep takes a number, an integer, a vector or a colour (a choice or flag can be toggled: "
                "--toggle " +
                p->name + "=A,B)";
        return std::nullopt;
    }
    const auto dots = value.find("..");
    const auto from = dots == std::string::npos ? std::nullopt : parse_float(value.substr(0, dots));
    const auto to = dots == std::string::npos ? std::nullopt : parse_float(value.substr(dots + 2));
    if (!from || !to) {
        error = "expected " + p->name + "=FROM..TO, two numbers (" + p->accepted() + ")";
        return std::nullopt;
    }
    for (const float end : {*from, *to}) {
        LabState probe;
        if (apply_assignment(probe, assignment(*p, end))) {
            error = "the sweep's end " + format_float(end) + " is out of range for " + p->name + ": expected " +
                    p->accepted();
            return std::nullopt;
        }
    }
    if (logarithmic && !(*from > 0.0f && *to > 0.0f)) {
        error = "--log needs both ends above 0 (a logarithm), not " + format_float(*from) + ".." + format_float(*to);
        return std::nullopt;
    }
    if (*from == *to) {
        error = "the sweep's ends are both " + format_float(*from) + ": nothing would change";
        return std::nullopt;
    }
    Animation a;
    a.kind = AnimationKind::Sweep;
    a.key = p->name;
    a.from = *from;
    a.to = *to;
    a.logarithmic = logarithmic;
    return a;
}

std::optional<Animation> parse_toggle(std::string_view text, std::string& error) {
    std::string value;
    const Param* p = split_key(text, "KEY=A,B, e.g. lighting=phong,blinn-phong", value, error);
    if (!p) return std::nullopt;
    const bool vector = p->type == ParamType::Vec3 || p->type == ParamType::Color;
    // The comma between A and B: the only one, or for a vector the third of five.
    std::size_t comma = value.find(',');
    for (int i = 0; vector && i < 2 && comma != std::string::npos; ++i) comma = value.find(',', comma + 1);
    if (comma == std::string::npos) {
        error = "expected " + p->name + (vector ? "=X,Y,Z,X,Y,Z (A then B)" : "=A,B") + ", two values (" +
                p->accepted() + ")";
        return std::nullopt;
    }
    Animation a;
    a.kind = AnimationKind::Toggle;
    a.key = p->name;
    a.first = value.substr(0, comma);
    a.second = value.substr(comma + 1);
    for (const std::string& v : {a.first, a.second}) {
        LabState probe;
        if (const auto problem = p->parse(probe, v)) {
            error = p->name + " " + *problem;
            return std::nullopt;
        }
    }
    if (trim(a.first) == trim(a.second)) {
        error = "both values are " + in_quotes(a.first) + ": nothing would change";
        return std::nullopt;
    }
    return a;
}

LabState animation_frame(const LabState& base, const Animation& a, int frame, int frames) {
    LabState state = base;
    switch (a.kind) {
        case AnimationKind::Orbit:
            state.camera = orbit(base.camera, 360.0f * float(frame) / float(frames), 0.0f);
            break;
        case AnimationKind::Sweep: {
            const float t = frames > 1 ? float(frame) / float(frames - 1) : 0.0f;
            const float v = a.logarithmic ? a.from * std::pow(a.to / a.from, t) : a.from + t * (a.to - a.from);
            // Rounding must not step past an end (256.00002 would be refused).
            const float inside = std::clamp(v, std::min(a.from, a.to), std::max(a.from, a.to));
            apply_assignment(state, assignment(*find_param(a.key), inside));  // checked by parse_sweep: in range
            break;
        }
        case AnimationKind::Toggle:
            apply_assignment(state, a.key + "=" + (2 * frame < frames ? a.first : a.second));
            break;
    }
    return state;
}

std::vector<std::string> invalid_frames(const LabState& base, const Animation& animation, int frames) {
    constexpr std::size_t kMostLines = 4;
    std::vector<std::string> errors;
    for (int i = 0; i < frames && errors.size() < kMostLines; ++i)
        for (const std::string& problem : validate(animation_frame(base, animation, i, frames)))
            if (errors.size() < kMostLines) errors.push_back("frame " + std::to_string(i + 1) + ": " + problem);
    return errors;
}

}  // namespace shadelab
