#include "compiler/backend/prelude.h"

#include <array>
#include <optional>
#include <stdexcept>

namespace shadetree::sl {

// Defined in the source that glsl_prelude/CMakeLists.txt generates: the text
// of glsl_prelude/NAME (e.g. "noise.glsl"), or an empty view.
std::string_view embeddedPreludeFile(std::string_view fileName);

namespace {

constexpr BuiltinFamily kFamilies[] = {
    BuiltinFamily::Math,   BuiltinFamily::Noise,    BuiltinFamily::Geometry, BuiltinFamily::Color,
    BuiltinFamily::Matrix, BuiltinFamily::String,   BuiltinFamily::Lighting, BuiltinFamily::Texture,
    BuiltinFamily::Message, BuiltinFamily::Raytrace,
};
constexpr size_t kFamilyCount = std::size(kFamilies);

char typeLetter(BaseType b) {
    switch (b) {
        case BaseType::Float: return 'f';
        case BaseType::String: return 's';
        case BaseType::Color: return 'c';
        case BaseType::Point: return 'p';
        case BaseType::Vector: return 'v';
        case BaseType::Normal: return 'n';
        case BaseType::Matrix: return 'm';
        case BaseType::Void: return 'x';
        case BaseType::Error: break;
    }
    return 'x';
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string> words(std::string_view s) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
        if (j > i) out.emplace_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

struct Line {
    size_t begin, end;  // [begin, end) in the file, end past the newline
    std::string_view text;  // without the newline
};

std::vector<Line> splitLines(std::string_view file) {
    std::vector<Line> lines;
    size_t pos = 0;
    while (pos < file.size()) {
        size_t nl = file.find('\n', pos);
        size_t end = nl == std::string_view::npos ? file.size() : nl + 1;
        size_t textEnd = nl == std::string_view::npos ? file.size() : nl;
        lines.push_back({pos, end, file.substr(pos, textEnd - pos)});
        pos = end;
    }
    return lines;
}

bool isComment(std::string_view line) { return trimmed(line).starts_with("//"); }

// "//@ NAME" -> NAME, "//@ requires A B" -> marker with dependencies.
struct Marker {
    bool isRequires = false;
    std::vector<std::string> names;
};
std::optional<Marker> marker(std::string_view line) {
    std::string_view t = trimmed(line);
    if (!t.starts_with("//@")) return std::nullopt;
    std::vector<std::string> w = words(t.substr(3));
    if (w.empty()) return std::nullopt;
    Marker m;
    if (w.front() == "requires") {
        m.isRequires = true;
        m.names.assign(w.begin() + 1, w.end());
    } else {
        m.names = std::move(w);
    }
    return m;
}

// An item starts at the first line of the comment block that names it and
// ends where the next item's block starts (blank lines at its end dropped).
std::vector<PreludeItem> parseItems(std::string_view file) {
    std::vector<Line> lines = splitLines(file);
    std::vector<PreludeItem> items;
    std::vector<size_t> starts;  // first line of each item
    for (size_t i = 0; i < lines.size(); ++i) {
        std::optional<Marker> m = marker(lines[i].text);
        if (!m || m->isRequires) continue;
        // The block: the comment lines directly above and below the name.
        size_t first = i;
        while (first > 0 && isComment(lines[first - 1].text)) --first;
        PreludeItem item;
        item.name = m->names.front();
        for (size_t j = first; j < lines.size() && isComment(lines[j].text); ++j)
            if (std::optional<Marker> r = marker(lines[j].text); r && r->isRequires)
                item.dependencies.insert(item.dependencies.end(), r->names.begin(), r->names.end());
        items.push_back(std::move(item));
        starts.push_back(first);
        while (i + 1 < lines.size() && isComment(lines[i + 1].text)) ++i;
    }
    auto blank = [&](size_t line) { return trimmed(lines[line].text).empty(); };
    for (size_t k = 0; k < items.size(); ++k) {
        size_t last = k + 1 < items.size() ? starts[k + 1] : lines.size();
        // Drop blank lines at the end, and a comment paragraph that stands
        // alone after the code (a section heading belongs to no item).
        for (;;) {
            while (last > starts[k] && blank(last - 1)) --last;
            size_t para = last;
            while (para > starts[k] && !blank(para - 1) && isComment(lines[para - 1].text)) --para;
            if (para == last || para == starts[k] || !blank(para - 1)) break;
            last = para;
        }
        size_t begin = lines[starts[k]].begin;
        items[k].text = file.substr(begin, lines[last - 1].end - begin);
    }
    return items;
}

size_t familyIndex(BuiltinFamily f) { return static_cast<size_t>(f); }

const std::array<std::vector<PreludeItem>, kFamilyCount>& allItems() {
    static const auto items = [] {
        std::array<std::vector<PreludeItem>, kFamilyCount> out;
        for (BuiltinFamily f : kFamilies) out[familyIndex(f)] = parseItems(preludeSource(f));
        return out;
    }();
    return items;
}

}  // namespace

std::string_view preludeSource(BuiltinFamily family) {
    return embeddedPreludeFile(std::string(builtinFamilyName(family)) + ".glsl");
}

std::string preludeName(const BuiltinOverload& o) {
    std::string params;
    for (const BuiltinParam& p : o.params) {
        if (p.anyType) {
            params += 'y';
            continue;
        }
        if (p.isOutput) params += 'o';
        params += typeLetter(p.type.base);
        if (p.type.isArray()) params += 'a';
    }
    switch (o.rest) {
        case Rest::None: break;
        case Rest::SameType: params += 'r'; break;
        case Rest::Any: params += 'e'; break;
        case Rest::Pairs: params += 'k'; break;
    }
    std::string name = "rsl_" + (o.function ? o.function->name : std::string("unknown")) + "_" +
                       typeLetter(o.result.base);
    if (!params.empty()) name += "_" + params;
    return name;
}

std::span<const PreludeItem> preludeItems(BuiltinFamily family) {
    return allItems()[familyIndex(family)];
}

namespace {

// The order in which families are emitted: an item may require items of its
// own family above it, or of a family earlier in this list ("matrix:NAME").
constexpr BuiltinFamily kEmitOrder[] = {
    BuiltinFamily::Math,    BuiltinFamily::Matrix,   BuiltinFamily::Noise,    BuiltinFamily::Geometry,
    BuiltinFamily::Color,   BuiltinFamily::String,   BuiltinFamily::Texture,  BuiltinFamily::Lighting,
    BuiltinFamily::Message, BuiltinFamily::Raytrace,
};

std::optional<BuiltinFamily> familyNamed(std::string_view name) {
    for (BuiltinFamily f : kFamilies)
        if (builtinFamilyName(f) == name) return f;
    return std::nullopt;
}

}  // namespace

std::string preludeFunctions(const std::vector<PreludeRef>& refs) {
    std::array<std::vector<bool>, kFamilyCount> wanted;
    for (BuiltinFamily f : kFamilies) wanted[familyIndex(f)].assign(preludeItems(f).size(), false);
    auto indexOf = [&](BuiltinFamily family, const std::string& name) {
        std::span<const PreludeItem> items = preludeItems(family);
        for (size_t i = 0; i < items.size(); ++i)
            if (items[i].name == name) return i;
        throw std::invalid_argument("the " + std::string(builtinFamilyName(family)) +
                                    " prelude has no function '" + name + "'");
    };
    std::vector<std::pair<BuiltinFamily, size_t>> pending;
    for (const PreludeRef& r : refs) pending.emplace_back(r.family, indexOf(r.family, r.name));
    while (!pending.empty()) {
        auto [family, i] = pending.back();
        pending.pop_back();
        if (wanted[familyIndex(family)][i]) continue;
        wanted[familyIndex(family)][i] = true;
        for (const std::string& d : preludeItems(family)[i].dependencies) {
            size_t colon = d.find(':');
            if (colon == std::string::npos) {
                pending.emplace_back(family, indexOf(family, d));
                continue;
            }
            std::optional<BuiltinFamily> other = familyNamed(d.substr(0, colon));
            if (!other)
                throw std::invalid_argument("prelude item '" + preludeItems(family)[i].name +
                                            "' requires an unknown family in '" + d + "'");
            pending.emplace_back(*other, indexOf(*other, d.substr(colon + 1)));
        }
    }
    std::string out;
    for (BuiltinFamily f : kEmitOrder) {
        std::span<const PreludeItem> items = preludeItems(f);
        for (size_t i = 0; i < items.size(); ++i) {
            if (!wanted[familyIndex(f)][i]) continue;
            out += items[i].text;
            out += '\n';
        }
    }
    return out;
}

std::string preludeFunctions(BuiltinFamily family, const std::vector<std::string>& names) {
    std::vector<PreludeRef> refs;
    for (const std::string& n : names) refs.push_back({family, n});
    return preludeFunctions(refs);
}

}  // namespace shadetree::sl
