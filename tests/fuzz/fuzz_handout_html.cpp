// The handout's HTML writer (cli/handout_html.h): the input's parts (split at NUL bytes) are a
// lesson's texts: title, summary, then for each step its title, Markdown, teacher notes, and a
// question with answers. Whatever they hold, the page runs nothing and leads nowhere unsafe,
// checked here on the page itself by a scanner of its own: no <script> element, no on...=
// attribute, every href an http, https, mailto or #fragment address and every src a data:image.
#include "cli/handout_html.h"
#include "fuzz_check.h"

#include <algorithm>
#include <cctype>

using namespace shadelab;
using namespace shadelab::fuzz;

namespace {

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

void require_safe_attribute(const std::string& name, const std::string& value, std::string_view tag) {
    require(!name.starts_with("on"), "no on...= attribute", tag);
    const std::string address = lower(value);
    if (name == "href")
        require(address.starts_with("#") || address.starts_with("http:") || address.starts_with("https:") ||
                    address.starts_with("mailto:"),
                "links only to http, https, mailto and #fragments", tag);
    if (name == "src") require(address.starts_with("data:image/"), "images only embedded", tag);
}

// The attributes of one tag's text (between '<' and '>'), as a browser reads them.
void require_safe_tag(std::string_view tag) {
    std::size_t i = 0;
    while (i < tag.size() && (std::isalnum(static_cast<unsigned char>(tag[i])) || tag[i] == '/' || tag[i] == '!')) ++i;
    require(lower(tag.substr(0, i)) != "script", "no <script> element", tag);
    while (i < tag.size()) {
        while (i < tag.size() && (std::isspace(static_cast<unsigned char>(tag[i])) || tag[i] == '/')) ++i;
        const std::size_t name_start = i;
        while (i < tag.size() && !std::isspace(static_cast<unsigned char>(tag[i])) && tag[i] != '=' && tag[i] != '/')
            ++i;
        const std::string name = lower(tag.substr(name_start, i - name_start));
        std::string value;
        if (i < tag.size() && tag[i] == '=') {
            ++i;
            const char quote = i < tag.size() && (tag[i] == '"' || tag[i] == '\'') ? tag[i] : '\0';
            const std::size_t value_start = quote ? ++i : i;
            while (i < tag.size() && (quote ? tag[i] != quote : !std::isspace(static_cast<unsigned char>(tag[i])))) ++i;
            value = std::string(tag.substr(value_start, i - value_start));
            if (quote && i < tag.size()) ++i;
        }
        if (!name.empty()) require_safe_attribute(name, value, tag);
    }
}

// Every tag of the page; the text of <style> is CSS, not tags.
void require_safe_page(std::string_view html) {
    require(lower(html).find("<script") == std::string::npos, "no <script anywhere");
    std::size_t i = 0;
    while ((i = html.find('<', i)) != std::string_view::npos) {
        if (html.substr(i, 4) == "<!--") {
            i = html.find("-->", i);
            continue;
        }
        std::size_t end = i + 1;
        for (char quote = '\0'; end < html.size() && (quote || html[end] != '>'); ++end)
            if (html[end] == '"' || html[end] == '\'') quote = quote == html[end] ? '\0' : quote ? quote : html[end];
        const std::string_view tag = html.substr(i + 1, end - i - 1);
        require_safe_tag(tag);
        i = lower(tag) == "style" ? html.find("</style>", end) : end;
    }
}

std::vector<std::string> parts_of(std::string_view text) {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
        const std::size_t end = text.find('\0', start);
        parts.emplace_back(text.substr(start, end - start));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

Lesson lesson_of(const std::vector<std::string>& parts) {
    Lesson lesson;
    lesson.title = parts[0];
    lesson.summary = parts.size() > 1 ? parts[1] : "";
    for (std::size_t i = 2; i < parts.size(); i += 5) {
        const auto part = [&](std::size_t k) { return i + k < parts.size() ? parts[i + k] : std::string(); };
        Step step;
        step.title = part(0);
        step.text = part(1);
        step.teacher_notes = part(2);
        step.check = Question{part(3), {Answer{part(4), true, part(3)}, Answer{part(1), false, part(2)}}};
        lesson.steps.push_back(std::move(step));
    }
    return lesson;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const Lesson lesson = lesson_of(parts_of(as_text(data, size)));
    // The writer is given the images it asks for when their names end in .png, as a lesson's
    // folder would give them: the page must then hold them embedded, and nothing else.
    const ImageEmbedder embed = [](const std::string& url, std::string& problem) -> std::optional<std::string> {
        if (url.ends_with(".png")) return "data:image/png;base64,iVBORw0KGgo=";
        problem = "not a .png";
        return std::nullopt;
    };
    std::vector<std::string> notes;
    const std::string html = handout_html(HandoutContent{lesson, {}, {64, 48}, true, embed}, notes);
    require_safe_page(html);
    require_messages(notes);
    return 0;
}
