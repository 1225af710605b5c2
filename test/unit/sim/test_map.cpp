#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "lost/sim/map.hpp"
#include "lost/sim/read_file.hpp"

using namespace lost::sim;
namespace fs = std::filesystem;

namespace {
// A scratch folder with a map YAML and its image, written per test.
struct MapFiles {
  fs::path dir = fs::temp_directory_path() / ("lost_map_" + std::to_string(::getpid()) + "_" + test_name());
  MapFiles() { fs::create_directories(dir / "img"); }
  // A parameterised test's name holds a '/': one folder per test, removed whole.
  static std::string test_name() {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    return name;
  }
  ~MapFiles() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  // 4x3 image: top row dark (wall), a mid-grey pixel, the rest white.
  void p5(const std::string& name = "img/m.pgm") const {
    std::string px = std::string(4, '\0') + std::string("\xfe\x80\xfe\xfe", 4) + std::string(4, '\xfe');
    write(name, "P5\n# comment\n4 3\n255\n" + px);
  }
  fs::path yaml(const std::string& body) const { return write("m.yaml", body); }
};
const char* kGood = "image: img/m.pgm\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}  // namespace

TEST(LoadMap, ReadsP5WithRelativeImageAndBottomUpRows) {
  MapFiles f;
  f.p5();
  auto map = load_map(f.yaml(kGood));
  ASSERT_TRUE(map) << map.error().code.what();
  EXPECT_EQ(map->width(), 4);
  EXPECT_EQ(map->height(), 3);
  EXPECT_DOUBLE_EQ(map->resolution(), 0.5);
  EXPECT_EQ(map->origin(), lost::core::Vec2(1.0, -2.0));
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(map->occupied(c, 2)) << c;   // the image's top row is the map's top
  EXPECT_FALSE(map->occupied(0, 1));
  EXPECT_TRUE(map->occupied(1, 1));   // grey 0x80: neither free nor occupied, a wall to the simulator
  EXPECT_FALSE(map->occupied(3, 0));
  EXPECT_TRUE(map->occupied(-1, 0));  // off the map
  EXPECT_TRUE(map->occupied_at({1.2, -0.6}));   // world point in the top row
}

TEST(LoadMap, ReadsP2AndNegate) {
  MapFiles f;
  f.write("img/m.pgm", "P2\n2 1\n15\n0 15\n");
  auto map = load_map(f.yaml("image: img/m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"));
  ASSERT_TRUE(map) << map.error().code.what();
  EXPECT_FALSE(map->occupied(0, 0));   // negated: dark is free
  EXPECT_TRUE(map->occupied(1, 0));
}

struct BadMap {
  const char* name;
  const char* yaml;
  const char* field;      // expected in the message
};

class LoadMapRejects : public ::testing::TestWithParam<BadMap> {};

TEST_P(LoadMapRejects, NamingFileAndField) {
  MapFiles f;
  f.p5();
  const fs::path path = f.yaml(GetParam().yaml);
  auto map = load_map(path);
  ASSERT_FALSE(map);
  const std::string what = map.error().code.what();
  EXPECT_NE(what.find(path.string()), std::string::npos) << what;
  EXPECT_NE(what.find(GetParam().field), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, LoadMapRejects,
    ::testing::Values(
        BadMap{"missing_resolution", "image: img/m.pgm\norigin: [0, 0, 0]\n", "resolution"},
        BadMap{"negative_resolution", "image: img/m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "resolution"},
        BadMap{"text_resolution", "image: img/m.pgm\nresolution: fine\norigin: [0, 0, 0]\n", "resolution"},
        BadMap{"short_origin", "image: img/m.pgm\nresolution: 0.1\norigin: [0, 0]\n", "origin"},
        BadMap{"rotated_origin", "image: img/m.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n", "origin"},
        BadMap{"missing_image", "resolution: 0.1\norigin: [0, 0, 0]\n", "image"},
        BadMap{"absent_image", "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n", "image"},
        BadMap{"bad_negate", "image: img/m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n", "negate"},
        BadMap{"bad_thresholds", "image: img/m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.9\n", "free_thresh"},
        BadMap{"unknown_key", "image: img/m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\ncolour: red\n", "colour"},
        BadMap{"not_yaml", "image: [unclosed\n", "YAML"},
        BadMap{"key_not_a_name", "[]: 1\n", "a key that is not a name"}),
    [](const ::testing::TestParamInfo<BadMap>& param_info) { return std::string(param_info.param.name); });

TEST(LoadMap, RejectsTruncatedAndForeignImages) {
  MapFiles f;
  f.write("img/m.pgm", "P5\n4 3\n255\nabc");
  auto map = load_map(f.yaml(kGood));
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().code.what().find("truncated"), std::string::npos);
  f.write("img/m.pgm", "\x89PNG\r\n");
  map = load_map(f.yaml(kGood));
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().code.what().find("not a PGM"), std::string::npos);
  EXPECT_EQ(map.error().code.field, "image");
}

// The header cannot make the parser allocate what the file does not hold (a
// 22-byte file claiming 200 M pixels once took the fuzzer past its 1-s limit);
// the tightest P2, one digit and one separator a pixel, still reads.
TEST(ParsePgm, RefusesAHeaderClaimingMorePixelsThanTheFileHolds) {
  for (const std::string bytes : {"P5 10000 20000 255\n\x01\x02\x03", "P2 10000 20000 255\n1 2 3\n", "P5 2 2 65535\n1234567"}) {
    const auto img = parse_pgm(bytes, "m.pgm");
    ASSERT_FALSE(img) << bytes;
    EXPECT_EQ(img.error().code.what(), "m.pgm: truncated PGM pixel data") << bytes;
  }
  const auto tight = parse_pgm("P2 3 1 255\n1 2 3", "m.pgm");
  ASSERT_TRUE(tight) << tight.error().code.what();
  EXPECT_EQ(tight->pixels, (std::vector<std::uint8_t>{1, 2, 3}));
}

TEST(LoadMap, MissingYamlFile) {
  auto map = load_map("/nonexistent/m.yaml");
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().code.what().find("/nonexistent/m.yaml"), std::string::npos);
}

// Whatever a path names, every loader answers with one FileError naming it:
// a directory (reading one throws inside yaml-cpp), a FIFO (it would never
// end), a file over the limit.
TEST(ReadFile, RefusesWhatIsNotAWholeRegularFileNamingIt) {
  MapFiles f;
  const auto reason = [](const fs::path& p, std::size_t max = kMaxYamlBytes) {
    const auto text = read_file(p, "a map file", max);
    return text ? std::string("(read)") : text.error().code.what();
  };
  EXPECT_EQ(reason(f.dir / "img"), (f.dir / "img").string() + ": is a directory, not a map file");
  EXPECT_EQ(reason(f.dir / "none.yaml"), (f.dir / "none.yaml").string() + ": cannot open a map file: no such file");
  ASSERT_EQ(::mkfifo((f.dir / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(reason(f.dir / "fifo"), (f.dir / "fifo").string() + ": not a regular file, so not a map file");
  const auto big = f.write("big.yaml", std::string(100, 'x'));
  EXPECT_NE(reason(big, 99).find("too large for a map file (100 bytes; at most 99)"), std::string::npos) << reason(big, 99);
  EXPECT_EQ(read_file(big, "a map file", 100).value(), std::string(100, 'x'));
  // Through the loaders: a directory as a map, and as a map's image.
  auto map = load_map(f.dir / "img");
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().code.what().find("is a directory"), std::string::npos) << map.error().code.what();
  map = load_map(f.yaml("image: img\nresolution: 0.5\norigin: [0, 0, 0]\n"));
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().code.field, "image");
  EXPECT_NE(map.error().code.what().find("is a directory, not a PGM image"), std::string::npos) << map.error().code.what();
}
