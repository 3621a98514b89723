// Randomised mutation of the shipped case files: every mutant either builds a
// scene or is refused with a CaseError; nothing else escapes (no crash, no
// other exception). The count of inputs tried is printed.
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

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
