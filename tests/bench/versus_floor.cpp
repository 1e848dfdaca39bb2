// ShadeLab next to its floors (floor_scene.h): each figure runs ShadeLab and its bare floor in turn,
// --runs times each (5 by default), and prints both medians and their ratio, measured in the same
// run, so that the load of a shared machine weighs on both alike. It reports and asserts nothing.
//
//   window/...   frames per second of `shadelab --benchmark-frames N` at 1280x720 (panel, a pick
//                and its gizmos; the lesson pane too where named) against floor_window at the same
//                size, tessellation, samples and lights (4 lights: ShadeLab's four default ones,
//                summed in both); ratio = ShadeLab / floor (1 is the floor).
//   cold_render  a whole `shadelab render --out X.png` process (800x600, the default state) against
//                floor_headless drawing the same sphere once to a PNG: wall time and peak memory
//                (the children's maximum resident set); ratio = ShadeLab / floor (1 is the floor).
//   shots        `shadelab shots lessons/*.toml` at 800x600: the time of the whole process divided
//                by the shots written, against floor_headless drawing as many pictures (the default
//                sphere, 4 samples) in one process, each read back and written, one after another.
//
// Usage: shadelab_versus_floor [--runs N] [--frames N] [--filter TEXT]   (window figures need DISPLAY)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Run {
    bool ok = false;
    double seconds = 0;
    double peak_megabytes = 0;
    std::string out;  // its stdout
};

// Runs args[0] with args (no shell), its stdout into a file; the wall time and the peak memory.
Run run(const std::vector<std::string>& args, const fs::path& scratch) {
    const fs::path out = scratch / "stdout.txt";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    Run result;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const bool started = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
    if (!started) return result;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return result;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.peak_megabytes = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
    result.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    result.out = text.str();
    return result;
}

// "... s: F frames per second at WxH" as shadelab and floor_window print it.
std::optional<double> frames_per_second(const std::string& out) {
    const auto at = out.find(" s: ");
    if (at == std::string::npos) return std::nullopt;
    return std::strtod(out.c_str() + at + 4, nullptr);
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n == 0 ? 0.0 : n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

std::string first_line_after(const std::string& text, const std::string& prefix) {
    const auto at = text.find(prefix);
    if (at == std::string::npos) return "";
    const auto begin = at + prefix.size();
    return text.substr(begin, text.find('\n', begin) - begin);
}

std::string cpu_model() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

struct Settings {
    int runs = 5;
    int frames = 100;
    std::string filter;
};

class Bench {
public:
    Bench(const Settings& settings, const fs::path& scratch) : settings_(settings), scratch_(scratch) {}

    // Window figure: frames per second, ShadeLab's options added to the common ones; with `lights`
    // lights shining in both (ShadeLab's default ones).
    void window(const std::string& name, int tessellation, int samples, std::vector<std::string> options,
                int lights = 1) {
        if (!wanted("window/" + name)) return;
        const std::string frames = std::to_string(settings_.frames);
        std::vector<std::string> shadelab = {SHADELAB_EXE,
                                             "--size",
                                             "1280x720",
                                             "--benchmark-frames",
                                             frames,
                                             "--set",
                                             "tessellation=" + std::to_string(tessellation)};
        if (samples == 1) shadelab.push_back("--no-antialiasing");
        if (lights > 1) shadelab.insert(shadelab.end(), {"--set", "lights=" + std::to_string(lights)});
        shadelab.insert(shadelab.end(), options.begin(), options.end());
        const std::vector<std::string> floor = {FLOOR_WINDOW_EXE,
                                                "--size",
                                                "1280x720",
                                                "--frames",
                                                frames,
                                                "--tessellation",
                                                std::to_string(tessellation),
                                                "--samples",
                                                std::to_string(samples),
                                                "--lights",
                                                std::to_string(lights)};
        std::vector<double> ours, floors;
        for (int i = 0; i < settings_.runs; ++i) {
            const Run a = run(shadelab, scratch_), b = run(floor, scratch_);
            const auto fa = frames_per_second(a.out), fb = frames_per_second(b.out);
            if (!a.ok || !b.ok || !fa || !fb) return failed("window/" + name);
            ours.push_back(*fa);
            floors.push_back(*fb);
            note_renderer(b.out);
        }
        const double o = median(ours), f = median(floors);
        std::printf("%-44s %9.1f fps %9.1f fps %7.2f\n", ("window/" + name).c_str(), o, f, o / f);
    }

    void cold_render() {
        if (!wanted("cold_render")) return;
        const std::string png = (scratch_ / "cold.png").string(), floor_png = (scratch_ / "floor.png").string();
        const std::vector<std::string> shadelab = {SHADELAB_EXE, "render", "--out", png};
        const std::vector<std::string> floor = {FLOOR_HEADLESS_EXE, "--size", "800x600", "--tessellation", "64",
                                                "--samples",        "4",      "--out",   floor_png};
        std::vector<double> our_time, floor_time, our_memory, floor_memory;
        for (int i = 0; i < settings_.runs; ++i) {
            const Run a = run(shadelab, scratch_), b = run(floor, scratch_);
            if (!a.ok || !b.ok) return failed("cold_render");
            our_time.push_back(a.seconds * 1000.0);
            floor_time.push_back(b.seconds * 1000.0);
            our_memory.push_back(a.peak_megabytes);
            floor_memory.push_back(b.peak_megabytes);
            note_renderer(b.out);
        }
        const double t = median(our_time), ft = median(floor_time), m = median(our_memory), fm = median(floor_memory);
        std::printf("%-44s %9.1f ms  %9.1f ms  %7.2f\n", "cold_render/time (800x600)", t, ft, t / ft);
        std::printf("%-44s %9.1f MB  %9.1f MB  %7.2f\n", "cold_render/peak memory", m, fm, m / fm);
    }

    // Shots against the headless floor drawing as many pictures in one process.
    void shots(const std::vector<std::string>& lessons) {
        if (!wanted("shots")) return;
        const fs::path out_dir = scratch_ / "shots";
        std::vector<std::string> shadelab = {SHADELAB_EXE, "shots"};
        shadelab.insert(shadelab.end(), lessons.begin(), lessons.end());
        shadelab.insert(shadelab.end(), {"--out-dir", out_dir.string(), "--size", "800x600"});
        std::vector<double> per_shot, floor_per_shot;
        for (int i = 0; i < settings_.runs; ++i) {
            fs::remove_all(out_dir);
            const Run a = run(shadelab, scratch_);
            const auto written = std::distance(fs::directory_iterator(out_dir), fs::directory_iterator());
            if (!a.ok || written == 0) return failed("shots");
            const Run b = run({FLOOR_HEADLESS_EXE, "--size", "800x600", "--tessellation", "64", "--samples", "4",
                               "--frames", std::to_string(written), "--out", (scratch_ / "floor-shot.png").string()},
                              scratch_);
            if (!b.ok) return failed("shots");
            per_shot.push_back(a.seconds * 1000.0 / double(written));
            floor_per_shot.push_back(b.seconds * 1000.0 / double(written));
            note_renderer(b.out);
        }
        const double o = median(per_shot), f = median(floor_per_shot);
        std::printf("%-44s %9.1f ms  %9.1f ms  %7.2f  (a shot, %zu lessons)\n", "shots lessons/*.toml (800x600)", o, f,
                    o / f, lessons.size());
    }

    void print_machine() const {
        std::printf("machine: %u cores (%s); %s\n", std::thread::hardware_concurrency(), cpu_model().c_str(),
                    renderer_.empty() ? "renderer unknown" : renderer_.c_str());
    }

private:
    bool wanted(const std::string& name) const {
        return settings_.filter.empty() || name.find(settings_.filter) != std::string::npos;
    }
    void failed(const std::string& name) { std::printf("%-44s did not run (a run failed)\n", name.c_str()); }
    void note_renderer(const std::string& floor_out) {
        if (renderer_.empty()) renderer_ = first_line_after(floor_out, "gl: ");
    }

    Settings settings_;
    fs::path scratch_;
    std::string renderer_;
};

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each figure as it is measured, also into a file
    Settings settings;
    for (int i = 1; i < argc; ++i) {
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        if (value && !std::strcmp(argv[i], "--runs") && (settings.runs = std::atoi(value)) > 0) ++i;
        else if (value && !std::strcmp(argv[i], "--frames") && (settings.frames = std::atoi(value)) > 0) ++i;
        else if (value && !std::strcmp(argv[i], "--filter")) settings.filter = argv[++i];
        else {
            std::fprintf(stderr, "%s: bad option '%s' (accepted: --runs N, --frames N, --filter TEXT)\n", argv[0],
                         argv[i]);
            return 2;
        }
    }
    const fs::path scratch = fs::temp_directory_path() / ("shadelab-versus-floor-" + std::to_string(getpid()));
    fs::create_directories(scratch / "data");
    setenv("XDG_DATA_HOME", (scratch / "data").c_str(), 1);  // a lesson's progress goes there, not the user's

    std::vector<std::string> lessons;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "lessons"))
        if (entry.path().extension() == ".toml") lessons.push_back(entry.path().string());
    std::sort(lessons.begin(), lessons.end());

    Bench bench(settings, scratch);
    const std::string heading = "figure (median of " + std::to_string(settings.runs) + " runs each)";
    std::printf("%-44s %13s %13s %7s\n", heading.c_str(), "ShadeLab", "floor", "ratio");
    const bool display = std::getenv("DISPLAY") && *std::getenv("DISPLAY");
    if (display) {
        const std::string lesson = (fs::path(SHADELAB_SOURCE_DIR) / "lessons" / "01-welcome.toml").string();
        for (int samples : {4, 1})
            for (int tessellation : {32, 64})
                bench.window(
                    "tess:" + std::to_string(tessellation) + "/samples:" + std::to_string(samples) + "/panel+pick",
                    tessellation, samples, {});
        for (int samples : {4, 1})
            bench.window("tess:64/samples:" + std::to_string(samples) + "/lesson+panel+pick", 64, samples,
                         {"--lesson", lesson, "--step", "2"});
        for (int samples : {4, 1})  // issue 12: four lights keep the ratio
            bench.window("tess:32/samples:" + std::to_string(samples) + "/4 lights+panel+pick", 32, samples, {}, 4);
    } else {
        std::printf("(no DISPLAY: the window figures need one; ./lab bench starts Xvfb)\n");
    }
    bench.cold_render();
    bench.shots(lessons);
    bench.print_machine();
    fs::remove_all(scratch);
    return 0;
}
