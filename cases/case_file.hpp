#pragma once
// Strict reading of TOML case files: every key read is recorded, and a key
// that nothing read is an error naming the key and its line.
#include <set>
#include <stdexcept>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "fluid/dim.hpp"

namespace emps {

struct CaseError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses path (a missing file or a syntax error is a CaseError naming the file
// and line), then applies "dotted.path=value" overrides (array elements by index).
toml::table loadCaseTable(const std::string& path, const std::vector<std::string>& overrides = {});
toml::table parseCaseText(const std::string& text, const std::string& sourceName = "case");
void applyOverride(toml::table& root, const std::string& assignment);

class CaseReader {
public:
    explicit CaseReader(const toml::table& root) : root_(root) {}

    bool has(const std::string& path) const;
    // A number at path; a missing key is an error unless a fallback is given.
    double number(const std::string& path) const;
    double number(const std::string& path, double fallback) const;
    double positive(const std::string& path) const;
    double positive(const std::string& path, double fallback) const;
    double nonNegative(const std::string& path) const;
    double nonNegative(const std::string& path, double fallback) const;
    long integer(const std::string& path, long fallback) const;
    bool flag(const std::string& path, bool fallback) const;
    std::string text(const std::string& path) const;
    std::string text(const std::string& path, const std::string& fallback) const;
    Vec vec(const std::string& path) const;
    std::vector<double> numbers(const std::string& path) const;
    std::size_t arrayLength(const std::string& path) const;

    // Throws for the first key present in the file that was never read.
    void rejectUnknown() const;
    [[noreturn]] void fail(const std::string& path, const std::string& rule) const;
    std::string where(const std::string& path) const;  // "key 'a.b' (line 7)"

private:
    const toml::node* find(const std::string& path) const;
    const toml::node& require(const std::string& path) const;
    const toml::table& root_;
    mutable std::set<std::string> used_;
};

}  // namespace emps
