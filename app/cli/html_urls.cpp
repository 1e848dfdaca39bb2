#include "cli/html_urls.h"

#include "core/message_text.h"

#include <algorithm>
#include <cctype>

namespace shadelab {

namespace {

constexpr std::string_view kLinkStart = "<a href=\"", kImageStart = "<img src=\"";

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

// The scheme of url ("https" in https://...), or "" for a relative address.
std::string scheme_of(std::string_view url) {
    const std::size_t colon = url.find(':');
    if (colon == std::string_view::npos || colon == 0) return "";
    const std::string_view scheme = url.substr(0, colon);
    const bool valid = std::isalpha(static_cast<unsigned char>(scheme[0])) &&
                       std::all_of(scheme.begin(), scheme.end(), [](char c) {
                           return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
                       });
    return valid ? lower(scheme) : "";
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string decoded_url(std::string_view url) {
    std::string out;
    for (std::size_t i = 0; i < url.size(); ++i) {
        if (url.substr(i, 5) == "&amp;") {
            out += '&';
            i += 4;
        } else if (url[i] == '%' && i + 2 < url.size() && hex_value(url[i + 1]) >= 0 && hex_value(url[i + 2]) >= 0) {
            out += char(hex_value(url[i + 1]) * 16 + hex_value(url[i + 2]));
            i += 2;
        } else {
            out += url[i];
        }
    }
    return out;
}

bool is_allowed_link(std::string_view url) {
    if (url.starts_with('#')) return true;
    const std::string scheme = scheme_of(url);
    return scheme == "http" || scheme == "https" || scheme == "mailto";
}

std::string filter_urls(std::string_view html, const ImageEmbedder& embed, std::vector<std::string>& notes) {
    std::string out;
    out.reserve(html.size());
    std::size_t i = 0;
    while (i < html.size()) {
        const std::string_view rest = html.substr(i);
        const bool link = rest.starts_with(kLinkStart), image = rest.starts_with(kImageStart);
        const std::size_t url_start = link ? kLinkStart.size() : image ? kImageStart.size() : 0;
        const std::size_t url_end = url_start ? rest.find('"', url_start) : std::string_view::npos;
        if (url_end == std::string_view::npos) {  // no address here: text, or another tag
            out += html[i++];
            continue;
        }
        const std::string url(rest.substr(url_start, url_end - url_start));
        const std::string shown_url = in_quotes(decoded_url(url));
        if (link) {
            if (is_allowed_link(url)) {
                out += rest.substr(0, url_end + 1);
            } else {
                out += "<a";  // no address: what follows the href (a title, '>') stays
                notes.push_back("the link " + shown_url +
                                " is not kept (a handout keeps http, https, mailto and #fragment links)");
            }
            i += url_end + 1;
            continue;
        }
        const std::size_t tag_end = std::min(rest.find('>', url_end), rest.size() - 1);
        std::string problem;
        const std::optional<std::string> data = embed(url, problem);
        if (data) out += std::string(kImageStart) + *data + std::string(rest.substr(url_end, tag_end + 1 - url_end));
        else notes.push_back("the image " + shown_url + " is not in the handout: " + problem);
        i += tag_end + 1;
    }
    return out;
}

}  // namespace shadelab
