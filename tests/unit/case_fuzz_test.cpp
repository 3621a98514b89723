// Randomised mutation of the shipped case files: every mutant either builds a
// scene or is refused with a CaseError; nothing else escapes (no crash, no
// other exception). The count of inputs tried is printed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <fmt/format.h>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"

using namespace emps;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string mutate(std::string s, std::mt19937& rng) {
    std::uniform_int_distribution<int> op(0, 5);
    std::uniform_int_distribution<std::size_t> at(0, s.size() - 1);
    const char junk[] = "=[]{}\".,#-+0123456789eE \nabcxyz_";
    std::uniform_int_distribution<std::size_t> pick(0, sizeof(junk) - 2);
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n && !s.empty(); ++k) {
        const std::size_t i = at(rng) % s.size();
        switch (op(rng)) {
            case 0: s.erase(i, 1); break;                                   // drop a character
            case 1: s.insert(s.begin() + static_cast<std::ptrdiff_t>(i), junk[pick(rng)]); break;  // insert one
            case 2: s[i] = junk[pick(rng)]; break;                          // replace one
            case 3: {                                                       // negate or blow up a number
                const auto j = s.find_first_of("0123456789", i);
                if (j != std::string::npos) s.insert(j, rng() % 2 ? "-" : "1e30");
                break;
            }
            case 4: {                                                       // duplicate a line
                const auto a = s.rfind('\n', i), b = s.find('\n', i);
                if (a != std::string::npos && b != std::string::npos) s.insert(b, s.substr(a, b - a));
                break;
            }
            default: s.erase(i, std::min<std::size_t>(s.size() - i, rng() % 40)); break;  // cut a chunk
        }
    }
    return s;
}
}  // namespace

TEST(CaseFuzz, MutantsBuildOrAreRefusedCleanly) {
    std::mt19937 rng(20261214);
    long tried = 0, refused = 0;
    // Cheap cases get most of the inputs; the drop jet builds a bigger geometry.
    const std::pair<const char*, int> plan[] = {{"hydrostatic.toml", 1500}, {"dam_break.toml", 300}, {"floating_block.toml", 300},
                                                {"drop_jet.toml", 150},    {"block_dislodgement.toml", 100},
                                                {"armour_layer.toml", 100}};
    for (const auto& [file, count] : plan) {
        const std::string text = slurp(std::string(EMPS_SOURCE_DIR) + "/cases/" + file);
        ASSERT_FALSE(text.empty()) << file;
        for (int k = 0; k < count; ++k) {
            const std::string m = mutate(text, rng);
            ++tried;
            try {
                buildScene(parseCaseText(m, file));
            } catch (const CaseError&) {
                ++refused;
            } catch (const std::exception& e) {
                ADD_FAILURE() << file << ": " << e.what() << "\n--- mutant ---\n" << m;
            }
        }
    }
    std::cout << "case-file fuzz: " << tried << " mutants, " << refused << " refused with a CaseError\n";
    EXPECT_GT(refused, tried / 4);  // the mutations do hit the checks
}

namespace {
// Every number of the table, depth first, as (node) pointers.
void numbers(toml::node& node, std::vector<toml::node*>& out) {
    if (auto* t = node.as_table()) {
        for (auto& [k, v] : *t) numbers(v, out);
    } else if (auto* a = node.as_array()) {
        for (std::size_t i = 0; i < a->size(); ++i) numbers(*a->get(i), out);
    } else if (node.is_integer() || node.is_floating_point()) {
        out.push_back(&node);
    }
}
}  // namespace

// Numbers typed in the wrong unit: one or two numbers of a shipped case
// scaled by 10^k, |k| = 1..6, 10^4 mutants over all shipped cases. Each
// builds or is refused with a CaseError within 5 s (a length 10^6 too long
// once made the builder run for minutes and die of bad_alloc; a case at the
// particle limit builds in about 1 s), and the process's peak memory stays
// under 2 GB.
TEST(CaseFuzz, NumbersScaledByPowersOfTenBuildOrAreRefusedQuickly) {
    std::mt19937 rng(20261216);
    std::vector<std::pair<std::string, toml::table>> cases;
    for (const auto& f : std::filesystem::directory_iterator(std::string(EMPS_SOURCE_DIR) + "/cases"))
        if (f.path().extension() == ".toml") cases.emplace_back(f.path().filename().string(), loadCaseTable(f.path().string()));
    std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ASSERT_GE(cases.size(), 10u);
    long tried = 0, refused = 0;
    double slowest = 0;
    std::string slowestMutant;
    const int perCase = static_cast<int>(std::ceil(10000.0 / static_cast<double>(cases.size())));
    for (const auto& [file, table] : cases) {
        for (int k = 0; k < perCase; ++k) {
            toml::table m = table;
            std::vector<toml::node*> nums;
            numbers(m, nums);
            ASSERT_FALSE(nums.empty());
            std::string what = file;
            for (int c = 0, n = 1 + static_cast<int>(rng() % 2); c < n; ++c) {
                toml::node* x = nums[rng() % nums.size()];
                const int power = static_cast<int>(1 + rng() % 6) * (rng() % 2 ? 1 : -1);
                const double factor = std::pow(10.0, power);
                if (auto* i = x->as_integer()) *i = static_cast<std::int64_t>(std::llround(static_cast<double>(i->get()) * factor));
                else *x->as_floating_point() = x->as_floating_point()->get() * factor;
                what += fmt::format(" x1e{}", power);
            }
            ++tried;
            const auto start = std::chrono::steady_clock::now();
            try {
                buildScene(m);
            } catch (const CaseError&) {
                ++refused;
            } catch (const std::exception& e) {
                ADD_FAILURE() << what << ": " << e.what();
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (seconds > slowest) {
                std::ostringstream text;
                text << m;
                slowest = seconds, slowestMutant = what + "\n" + text.str();
            }
        }
    }
    rusage use{};
    getrusage(RUSAGE_SELF, &use);
    std::cout << "scaled numbers: " << tried << " mutants, " << refused << " refused; slowest " << slowest
              << " s; peak memory " << use.ru_maxrss / 1024 << " MB\n";
    EXPECT_GE(tried, 10000);
    EXPECT_LT(slowest, 5.0) << slowestMutant;
    EXPECT_LT(use.ru_maxrss, 2L * 1024 * 1024);  // kB
}

namespace {
// "blocks.0.size.1" (the case's dotted form) as toml++ writes it: "blocks[0].size[1]".
std::string tomlPath(const std::string& dotted) {
    std::string out;
    std::size_t start = 0;
    while (start <= dotted.size()) {
        const std::size_t end = std::min(dotted.find('.', start), dotted.size());
        const std::string part = dotted.substr(start, end - start);
        const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
        out += index ? "[" + part + "]" : (out.empty() ? "" : ".") + part;
        start = end + 1;
    }
    return out;
}
}  // namespace

// Every number of every shipped case multiplied by 10^6, one at a time: the
// case builds or is refused within 2 s, and a refusal for size names the
// number that was changed (a length typed in micrometres as metres, say).
TEST(CaseFuzz, EachNumberTimesAMillionIsRefusedByItsKeyQuickly) {
    long tried = 0, bySize = 0;
    for (const auto& f : std::filesystem::directory_iterator(std::string(EMPS_SOURCE_DIR) + "/cases")) {
        if (f.path().extension() != ".toml") continue;
        const toml::table table = loadCaseTable(f.path().string());
        toml::table copy = table;
        std::vector<toml::node*> nums;
        numbers(copy, nums);
        for (std::size_t k = 0; k < nums.size(); ++k) {
            toml::table m = table;
            std::vector<toml::node*> mine;
            numbers(m, mine);
            if (auto* i = mine[k]->as_integer()) *i = i->get() * 1000000;
            else *mine[k]->as_floating_point() = mine[k]->as_floating_point()->get() * 1e6;
            const auto start = std::chrono::steady_clock::now();
            std::string what;
            try {
                buildScene(m);
            } catch (const CaseError& e) {
                what = e.what();
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            ++tried;
            EXPECT_LT(seconds, 2.0) << f.path().filename() << " number " << k << ": " << what;
            if (what.find("too large") != std::string::npos) {
                ++bySize;
                // The named key's value is the one that was scaled.
                const auto q0 = what.find('\''), q1 = what.find('\'', q0 + 1);
                const std::string key = what.substr(q0 + 1, q1 - q0 - 1);
                const toml::node* named = m.at_path(tomlPath(key)).node();
                const double value = mine[k]->value<double>().value_or(0.0);
                EXPECT_EQ(named, mine[k]) << f.path().filename() << ": number " << k << " scaled to " << value << ", " << what;
            }
        }
    }
    std::cout << "times a million: " << tried << " numbers, " << bySize << " refused for size\n";
    EXPECT_GT(bySize, 10);
}
