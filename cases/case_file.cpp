#include "cases/case_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>

namespace emps {

namespace {
std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string item; std::getline(ss, item, '.');) parts.push_back(item);
    return parts;
}

bool isIndex(const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

constexpr const char* kFromSet = "--set";

std::string lineOf(const toml::node& n) {
    const auto& src = n.source();
    if (src.path && *src.path == kFromSet) return " (from --set)";
    return src.begin.line ? fmt::format(" (line {})", src.begin.line) : std::string{};
}
}  // namespace

toml::table parseCaseText(const std::string& text, const std::string& sourceName) {
    try {
        return toml::parse(text, sourceName);
    } catch (const toml::parse_error& e) {
        throw CaseError(fmt::format("{}: syntax error at line {}, column {}: {}", sourceName,
                                    e.source().begin.line, e.source().begin.column, e.description()));
    }
}

toml::table loadCaseTable(const std::string& path, const std::vector<std::string>& overrides) {
    if (!std::filesystem::is_regular_file(path)) throw CaseError(fmt::format("case file '{}' does not exist", path));
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        throw CaseError(fmt::format("{}: syntax error at line {}, column {}: {}", path, e.source().begin.line,
                                    e.source().begin.column, e.description()));
    }
    for (const auto& o : overrides) applyOverride(root, o);
    return root;
}

void applyOverride(toml::table& root, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw CaseError(fmt::format("--set '{}': expected KEY=VALUE", assignment));
    const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
    // "blocks.*.density=1500": the same assignment for every element of the array.
    if (const auto star = key.find(".*."); star != std::string::npos) {
        const std::string head = key.substr(0, star), tail = key.substr(star + 3);
        toml::node* arr = root.at_path(head).node();
        if (!arr || !arr->is_array()) throw CaseError(fmt::format("--set '{}': '{}' is not an array", key, head));
        for (std::size_t i = 0; i < arr->as_array()->size(); ++i) applyOverride(root, fmt::format("{}.{}.{}={}", head, i, tail, value));
        return;
    }
    // The value is read as TOML (numbers, booleans, arrays, quoted strings); bare words are strings.
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value, std::string_view(kFromSet));
    } catch (const toml::parse_error&) {
        parsed = toml::table{{"v", value}};
    }
    const auto parts = splitPath(key);
    toml::node* cur = &root;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        if (auto* t = cur->as_table()) {
            if (!t->contains(parts[k])) t->insert(parts[k], toml::table{});
            cur = t->get(parts[k]);
        } else if (auto* a = cur->as_array(); a && isIndex(parts[k])) {
            const std::size_t i = std::stoul(parts[k]);
            if (i >= a->size())
                throw CaseError(fmt::format("--set '{}': index {} past the end of an array of {}", key, i, a->size()));
            cur = a->get(i);
        } else {
            throw CaseError(fmt::format("--set '{}': '{}' is not a table or array index", key, parts[k]));
        }
    }
    toml::node& v = *parsed.get("v");
    if (auto* t = cur->as_table()) {
        t->insert_or_assign(parts.back(), std::move(v));
    } else if (auto* a = cur->as_array(); a && isIndex(parts.back()) && std::stoul(parts.back()) < a->size()) {
        a->replace(a->begin() + static_cast<std::ptrdiff_t>(std::stoul(parts.back())), std::move(v));
    } else {
        throw CaseError(fmt::format("--set '{}': cannot assign there", key));
    }
}

const toml::node* CaseReader::find(const std::string& path) const {
    const toml::node* cur = &root_;
    for (const auto& part : splitPath(path)) {
        if (const auto* t = cur->as_table()) {
            cur = t->get(part);
        } else if (const auto* a = cur->as_array(); a && isIndex(part)) {
            cur = a->get(std::stoul(part));
        } else {
            cur = nullptr;
        }
        if (!cur) return nullptr;
    }
    return cur;
}

bool CaseReader::has(const std::string& path) const { return find(path) != nullptr; }

std::string CaseReader::where(const std::string& path) const {
    const toml::node* n = find(path);
    return fmt::format("key '{}'{}", path, n ? lineOf(*n) : std::string{});
}

void CaseReader::fail(const std::string& path, const std::string& rule) const {
    throw CaseError(fmt::format("{}: {}", where(path), rule));
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
            diag = up;
        }
    }
    return row[b.size()];
}
}  // namespace

const toml::node& CaseReader::require(const std::string& path) const {
    const toml::node* n = find(path);
    if (!n) {
        // A missing key is most often a misspelt one: name the likely culprit.
        const auto dot = path.rfind('.');
        const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
        const std::string leaf = path.substr(dot == std::string::npos ? 0 : dot + 1);
        const toml::node* p = parent.empty() ? &root_ : find(parent);
        if (const auto* t = p ? p->as_table() : nullptr)
            for (const auto& [k, v] : *t) {
                const std::string key(k.str());
                if (key != leaf && editDistance(key, leaf) <= 2)
                    throw CaseError(fmt::format("missing key '{}'; found unknown key '{}'{} instead", path,
                                                parent.empty() ? key : parent + "." + key, lineOf(v)));
            }
        throw CaseError(fmt::format("missing key '{}'", path));
    }
    used_.insert(path);
    return *n;
}

double CaseReader::number(const std::string& path) const {
    const auto v = require(path).value<double>();
    if (!v) fail(path, "must be a number");
    if (!std::isfinite(*v)) fail(path, "must be finite");
    return *v;
}

double CaseReader::number(const std::string& path, double fallback) const {
    return has(path) ? number(path) : fallback;
}

double CaseReader::positive(const std::string& path) const {
    const double v = number(path);
    if (!(v > 0.0)) fail(path, fmt::format("must be > 0 (got {})", v));
    return v;
}

double CaseReader::positive(const std::string& path, double fallback) const {
    return has(path) ? positive(path) : fallback;
}

double CaseReader::nonNegative(const std::string& path) const {
    const double v = number(path);
    if (v < 0.0) fail(path, fmt::format("must be >= 0 (got {})", v));
    return v;
}

double CaseReader::nonNegative(const std::string& path, double fallback) const {
    return has(path) ? nonNegative(path) : fallback;
}

long CaseReader::integer(const std::string& path, long fallback) const {
    if (!has(path)) return fallback;
    const auto v = require(path).value<int64_t>();
    if (!v || !require(path).is_integer()) fail(path, "must be an integer");
    return static_cast<long>(*v);
}

bool CaseReader::flag(const std::string& path, bool fallback) const {
    if (!has(path)) return fallback;
    const auto& n = require(path);
    if (!n.is_boolean()) fail(path, "must be true or false");
    return *n.value<bool>();
}

std::string CaseReader::text(const std::string& path) const {
    const auto& n = require(path);
    if (!n.is_string()) fail(path, "must be a string");
    return *n.value<std::string>();
}

std::string CaseReader::text(const std::string& path, const std::string& fallback) const {
    return has(path) ? text(path) : fallback;
}

std::vector<double> CaseReader::numbers(const std::string& path) const {
    const auto* a = require(path).as_array();
    if (!a) fail(path, "must be an array of numbers");
    std::vector<double> out;
    for (const auto& e : *a) {
        const auto v = e.value<double>();
        if (!v || !std::isfinite(*v)) fail(path, "must be an array of finite numbers");
        out.push_back(*v);
    }
    return out;
}

Vec CaseReader::vec(const std::string& path) const {
    const auto v = numbers(path);
    if (static_cast<int>(v.size()) != kDim) fail(path, fmt::format("must have {} components", kDim));
    return Eigen::Map<const Vec>(v.data());
}

std::size_t CaseReader::arrayLength(const std::string& path) const {
    const toml::node* n = find(path);
    if (!n) return 0;
    const auto* a = n->as_array();
    if (!a) fail(path, "must be an array");
    return a->size();
}

void CaseReader::rejectUnknown() const {
    // Depth-first walk over the leaves; a leaf is known when it was read.
    auto walk = [&](auto&& self, const toml::node& node, const std::string& prefix) -> void {
        if (used_.count(prefix)) return;
        if (const auto* t = node.as_table()) {
            for (const auto& [k, v] : *t) self(self, v, prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()));
            return;
        }
        if (const auto* a = node.as_array(); a && !a->empty() && a->front().is_table()) {
            for (std::size_t i = 0; i < a->size(); ++i) self(self, *a->get(i), fmt::format("{}.{}", prefix, i));
            return;
        }
        throw CaseError(fmt::format("unknown key '{}'{}", prefix, lineOf(node)));
    };
    walk(walk, root_, "");
}

}  // namespace emps
