// README's parameter table is the one the program makes from scene/parameters.h.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "cli/parameter_table.h"
#include "test_support.h"

namespace {

constexpr std::string_view kBegin = "<!-- parameter table: made by rt::cli::parameter_table_markdown() -->\n";
constexpr std::string_view kEnd = "<!-- end of the parameter table -->";

TEST(Readme, ParameterTableIsTheProgramsOwn) {
    const std::string readme = rt::test::slurp(rt::test::source_dir() / "README.md");
    const std::size_t begin = readme.find(kBegin);
    ASSERT_NE(begin, std::string::npos) << "README lacks the line " << kBegin;
    const std::size_t from = begin + kBegin.size(), end = readme.find(kEnd, from);
    ASSERT_NE(end, std::string::npos) << "README lacks the line " << kEnd;
    const std::string table = rt::cli::parameter_table_markdown();
    if (std::getenv("RT_BLESS_GOLDENS")) {  // as the image goldens: rewrite, then read the diff
        std::ofstream(rt::test::source_dir() / "README.md")
            << readme.substr(0, from) << table << readme.substr(end);
        GTEST_SKIP() << "rewrote README's parameter table";
    }
    EXPECT_EQ(readme.substr(from, end - from), table) << "re-bless with RT_BLESS_GOLDENS=1";
}

}  // namespace
