#include "cli/check_lesson_command.h"

#include "cli/exit_codes.h"
#include "core/compare.h"
#include "core/mesh_loading.h"
#include "lessons/claims.h"
#include "core/message_text.h"
#include "lessons/lesson_parser.h"
#include "platform/headless_lab.h"
#include "render/shader_program.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

namespace shadelab {

namespace {

// What CLI11 fills for `check-lesson`: the files.
class CheckLessonArguments {
public:
    void add_to(CLI::App& app) {
        app.add_option("FILE", files_, "the lesson files (.toml) to check")->type_name("FILE.toml");
    }
    std::vector<std::string> read(const CLI::App& app, std::vector<std::string>& errors) const {
        report_left_over(app, "check-lesson takes lesson files", errors);
        if (files_.empty()) errors.push_back("name at least one lesson file (.toml)");
        return files_;
    }

private:
    std::vector<std::string> files_;
};

// The readouts claims are judged against: the CPU reference in a kClaimViewSize view, or, for a
// step with a claim on the GPU's pixel, a frame drawn headless with GL (made on first need).
class ClaimJudge {
public:
    // The false claims of one step, as FILE:LINE:COLUMN lines; GPU claims are counted in
    // unjudged() instead when there is no GL.
    std::vector<std::string> false_claims(const Lesson& lesson, std::size_t step) {
        const std::vector<Claim>& claims = lesson.steps[step].claims;
        if (claims.empty()) return {};
        LabState state = apply_step(LabState{}, lesson, step);
        const ObjLoadResult mesh = load_state_mesh(state);
        if (!mesh.mesh)
            return {lesson.source.string() + ":" + std::to_string(claims.front().line) + ":" +
                    std::to_string(claims.front().column) + ": the claims of step " + std::to_string(step + 1) +
                    " cannot be judged: " + mesh.errors.front()};
        const bool gpu = std::any_of(claims.begin(), claims.end(), [](const Claim& c) { return needs_gpu(c); });
        const PickReadouts readouts = gpu && gl_lab() ? drawn_readouts(state, *mesh.mesh)
                                                      : computed_readouts(state, *mesh.mesh);
        std::vector<std::string> lines;
        for (const Claim& claim : claims) {
            if (needs_gpu(claim) && !lab_) {
                ++unjudged_;
                continue;
            }
            if (auto line = false_claim(lesson, claim, state, readouts)) lines.push_back(std::move(*line));
        }
        return lines;
    }
    std::size_t unjudged() const { return unjudged_; }
    const std::string& gl_error() const { return gl_error_; }

private:
    HeadlessLab* gl_lab() {
        if (!lab_ && gl_error_.empty()) {
            lab_ = HeadlessLab::create(kClaimViewSize, find_shader_directory(), gl_error_);
            if (lab_) lab_->view().ui.show_panel = false;  // the whole framebuffer is the 3D view
        }
        return lab_.get();
    }
    PickReadouts drawn_readouts(LabState& state, const Mesh& mesh) {
        lab_->view().use_mesh(state, mesh);
        lab_->frame(state);
        return lab_->view().info().readouts();
    }
    // The CPU reference alone: in a compare view the pick's band found without a drawn frame.
    static PickReadouts computed_readouts(const LabState& state, const Mesh& mesh) {
        const int band = band_at(state, state.pick.position, kClaimViewSize);
        std::vector<Readout> bands = band_readouts_at_pick(state, mesh, kClaimViewSize);
        Readout pick = bands.empty() ? readout_at_pick(state, mesh, kClaimViewSize) : bands[std::size_t(band)];
        return {std::move(pick), band, std::move(bands)};
    }

    std::unique_ptr<HeadlessLab> lab_;
    std::string gl_error_;
    std::size_t unjudged_ = 0;
};

int check_lessons(const std::vector<std::string>& files) {
    bool all_good = true;
    ClaimJudge judge;
    for (const std::string& file : files) {
        const LessonLoadResult result = load_lesson(file);
        if (!result.lesson) {
            all_good = false;
            for (const std::string& error : result.errors) std::cerr << escape_controls(error) << "\n";
            continue;
        }
        const Lesson& lesson = *result.lesson;
        std::size_t claims = 0, false_claims = 0;
        for (std::size_t step = 0; step < lesson.steps.size(); ++step) {
            claims += lesson.steps[step].claims.size();
            for (const std::string& line : judge.false_claims(lesson, step)) {
                std::cerr << escape_controls(line) << "\n";
                ++false_claims;
            }
        }
        if (false_claims > 0) {
            all_good = false;
            continue;
        }
        std::cout << escape_controls(file) << ": ok, " << lesson.steps.size() << " steps, " << claims << " claims ("
                  << shown(lesson.title) << ")\n";
    }
    if (!all_good) return kExitBadInput;
    if (judge.unjudged() > 0) {
        std::cerr << "shadelab check-lesson: " << judge.unjudged()
                  << " claims on the GPU's pixel (readout.pixel_r, _g, _b) were not judged: they need a frame "
                     "drawn with OpenGL, and none could be made: "
                  << judge.gl_error() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

Subcommand add_check_lesson_command(CLI::App& shadelab) {
    return add_subcommand<CheckLessonArguments>(
        shadelab, "check-lesson",
        "validate lesson files and judge their claims in each step's state, every problem as FILE:LINE:COLUMN: "
        "(see lessons/FORMAT.md)",
        check_lessons);
}

}  // namespace shadelab
