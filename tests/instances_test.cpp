#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "graspack/instances/br_generator.hpp"
#include "graspack/core/prng.hpp"
#include "graspack/instances/stream.hpp"
#include "graspack/instances/thpack.hpp"
#include "graspack/io/error.hpp"

using namespace graspack::instances;
using namespace graspack::core;
using graspack::io::InputError;
using graspack::io::TextFile;

namespace {
std::string published(int c) {
  return std::string(GRASPACK_SOURCE_DIR) + "/instances/published/thpack" + std::to_string(c) + ".txt";
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// Parses `text` as thpack and returns the error message (empty when it parsed).
std::string thpack_error(const std::string& text) {
  try {
    read_thpack(TextFile::from_string("bad.txt", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}
const std::string kHead = " 1\n 1 2502505\n 587 233 220\n 2\n";
const std::string kBox1 = " 1 108 0 76 0 30 1 40\n";
const std::string kBox2 = " 2 110 0 43 1 25 1 33\n";
}  // namespace

TEST(ParkMiller, FirstDrawsFromSeedOneAreTheMinimalStandardSequence) {
  ParkMiller g(1);
  const std::uint32_t expected[] = {16807u, 282475249u, 1622650073u, 984943658u, 1144108930u,
                                    470211272u, 101027544u, 1457850878u, 1458777923u, 2007237709u};
  for (std::uint32_t e : expected) EXPECT_EQ(g.next(), e);
  ParkMiller h(1);
  std::uint32_t x = 0;
  for (int i = 0; i < 10000; ++i) x = h.next();
  EXPECT_EQ(x, 1043618065u);  // Park & Miller (1988): the 10,000th value from seed 1
}

TEST(ParkMiller, NoOverflowNearTheModulusAndRealDrawsInUnitInterval) {
  ParkMiller g(ParkMiller::kModulus - 1);  // the largest state: 16807 (M-1) mod M = M - 16807
  EXPECT_EQ(g.next(), ParkMiller::kModulus - 16807u);
  ParkMiller r(2502505);
  EXPECT_DOUBLE_EQ(r.uniform(), (16807.0 * 2502505 - 19.0 * 2147483647.0) / 2147483647.0);
  EXPECT_THROW(ParkMiller(0), std::invalid_argument);
  EXPECT_THROW(ParkMiller(ParkMiller::kModulus), std::invalid_argument);
}

TEST(BrGenerator, ReproducesPublishedBR1toBR7ByteForByte) {
  for (int c = 1; c <= 7; ++c) {
    std::vector<Problem> mine;
    for (int p = 1; p <= 100; ++p) mine.push_back(generate_br_problem(c, p));
    std::ostringstream out;
    write_thpack(out, mine);
    const std::string theirs = slurp(published(c));
    ASSERT_FALSE(theirs.empty()) << "missing " << published(c);
    EXPECT_EQ(out.str(), theirs) << "class BR" << c;
  }
}

TEST(BrGenerator, MatchesPublishedFilesTokenForTokenThroughTheReader) {
  for (int c = 1; c <= 7; ++c) {
    const std::vector<Problem> theirs = read_thpack_file(published(c));
    ASSERT_EQ(theirs.size(), 100u);
    for (int p = 1; p <= 100; ++p) {
      const Problem mine = generate_br_problem(c, p);
      const Problem& ref = theirs[static_cast<std::size_t>(p - 1)];
      ASSERT_EQ(mine.seed(), ref.seed());
      ASSERT_EQ(mine.container(), ref.container());
      ASSERT_EQ(mine.types().size(), ref.types().size());
      for (std::size_t i = 0; i < ref.types().size(); ++i) {
        EXPECT_EQ(mine.types()[i].dims, ref.types()[i].dims) << "BR" << c << " problem " << p << " type " << i + 1;
        EXPECT_EQ(mine.types()[i].may_be_vertical, ref.types()[i].may_be_vertical);
        EXPECT_EQ(mine.types()[i].count, ref.types()[i].count);
      }
    }
  }
}

TEST(BrGenerator, EveryClassObeysTheGeneratorsRules) {
  for (int c = 0; c <= 15; ++c) {
    for (int p : {1, 37, 100}) {
      const Problem pr = generate_br_problem(c, p);
      ASSERT_EQ(pr.types().size(), static_cast<std::size_t>(BrClass::kBoxTypes[static_cast<std::size_t>(c)]));
      EXPECT_LE(pr.box_volume(), pr.container_volume());
      for (const BoxType& t : pr.types()) {
        EXPECT_GE(t.dims[0], t.dims[1]);
        EXPECT_GE(t.dims[1], t.dims[2]);
        EXPECT_GE(t.dims[2], 20);
        EXPECT_LE(t.dims[0], 120);
        EXPECT_GE(t.count, 1);
        for (int j = 0; j < 3; ++j) EXPECT_EQ(t.may_be_vertical[j], t.dims[j] < 2 * t.dims[2]);
      }
      // The box types come first in the draw sequence, so every class shares
      // the leading types of the problem with the same seed.
      const Problem br15 = generate_br_problem(15, p);
      for (std::size_t i = 0; i < pr.types().size(); ++i) EXPECT_EQ(pr.types()[i].dims, br15.types()[i].dims);
    }
  }
}

TEST(BrGenerator, RejectsUnknownClassesAndProblems) {
  EXPECT_THROW(generate_br_problem(16, 1), std::invalid_argument);
  EXPECT_THROW(generate_br_problem(3, 0), std::invalid_argument);
  EXPECT_THROW(generate_br_problem(3, 101), std::invalid_argument);
  EXPECT_EQ(BrClass::parse("br12"), 12);
  EXPECT_EQ(BrClass::parse("7"), 7);
  EXPECT_THROW(BrClass::parse("BR"), std::invalid_argument);
  EXPECT_THROW(BrClass::parse("BR1x"), std::invalid_argument);
}

TEST(Thpack, CopesWithCrlfTabsRunsOfSpacesAndNoFinalNewline) {
  const std::string messy = "100\r\n1\t2502505\r\n587   233 220\r\n\r\n3\r\n" +
                            std::string("1 108 0 76 0 30 1 40\r\n2\t110 0 43 1 25 1 33\r\n3 92 1 81 1 55 1 39");
  // Only problem 1 is present, so declare P = 1.
  const std::string text = "1" + messy.substr(3);
  const auto problems = read_thpack(TextFile::from_string("messy.txt", text));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].types()[2].count, 39);
  EXPECT_EQ(problems[0].types()[1].dims, (std::array<int, 3>{110, 43, 25}));
}

TEST(Thpack, MalformedInputNamesFileLineAndWhatWasExpected) {
  // Truncated problem: n = 2 but the file ends after one box type.
  EXPECT_EQ(thpack_error(kHead + kBox1),
            "bad.txt:6: unexpected end of file: expected box type 2 of 2 (problem 1 declares n = 2)");
  // Non-numeric token.
  EXPECT_EQ(thpack_error(kHead + " 1 1O8 0 76 0 30 1 40\n" + kBox2),
            "bad.txt:5: box length: expected an integer, got '1O8'");
  // Negative and zero dimensions.
  EXPECT_EQ(thpack_error(kHead + " 1 -108 0 76 0 30 1 40\n" + kBox2),
            "bad.txt:5: box length: -108 is out of range [1, 1000000]");
  EXPECT_EQ(thpack_error(kHead + kBox1 + " 2 110 0 0 1 25 1 33\n"), "bad.txt:6: box width: 0 is out of range [1, 1000000]");
  EXPECT_EQ(thpack_error(" 1\n 1 2502505\n 587 0 220\n 1\n" + kBox1),
            "bad.txt:3: container width: 0 is out of range [1, 1000000]");
  // Flag not 0/1.
  EXPECT_EQ(thpack_error(kHead + " 1 108 2 76 0 30 1 40\n" + kBox2),
            "bad.txt:5: vertical-orientation flag after the length must be 0 or 1, got '2'");
  // Count 0.
  EXPECT_EQ(thpack_error(kHead + kBox1 + " 2 110 0 43 1 25 1 0\n"), "bad.txt:6: box count: 0 is out of range [1, 100000]");
  // Limits: no file may ask for more items than one run can pack.
  EXPECT_EQ(thpack_error(kHead + kBox1 + " 2 110 0 43 1 25 1 100001\n"),
            "bad.txt:6: box count: 100001 is out of range [1, 100000]");
  EXPECT_EQ(thpack_error(kHead + " 1 108 0 76 0 30 1 60000\n 2 110 0 43 1 25 1 60000\n"),
            "bad.txt:6: problem 1 has more than 100000 boxes in all");
  // n mismatch: n = 3 declared, two box lines, then the next problem's header.
  EXPECT_EQ(thpack_error(" 2\n 1 2502505\n 587 233 220\n 3\n" + kBox1 + kBox2 + " 2 2502605\n 587 233 220\n 1\n" + kBox1),
            "bad.txt:7: expected box type 3 of 3 (problem 1 declares n = 3) as 8 fields 'i len f wid f hgt f count', "
            "got 2 fields (fewer box type lines than n?)");
  // n mismatch the other way: more box lines than n.
  EXPECT_EQ(thpack_error(" 1\n 1 2502505\n 587 233 220\n 1\n" + kBox1 + kBox2),
            "bad.txt:6: unexpected data after the last of the P = 1 problems");
  // Box type index out of sequence.
  EXPECT_EQ(thpack_error(kHead + kBox1 + " 3 110 0 43 1 25 1 33\n"), "bad.txt:6: box type index is 3, expected 2");
  // Fewer problems than P.
  EXPECT_EQ(thpack_error(" 2\n 1 2502505\n 587 233 220\n 1\n" + kBox1),
            "bad.txt:6: unexpected end of file: expected 'p seed' of problem 2 of 2");
  // Empty file and a box with no resting orientation.
  EXPECT_EQ(thpack_error(""), "bad.txt:1: unexpected end of file: expected the number of problems P");
  EXPECT_EQ(thpack_error(" 1\n 1 2502505\n 587 233 220\n 1\n 1 108 0 76 0 30 0 40\n"),
            "bad.txt:5: box type 1: no dimension may be vertical, so the box has no resting orientation");
}

TEST(Stream, FootprintRestsOnTheLargestAllowedFace) {
  BoxType t{1, {110, 43, 25}, {false, true, true}, 1};
  EXPECT_EQ(resting_footprint(t), (std::array<int, 3>{110, 43, 25}));
  t.may_be_vertical = {true, true, false};  // the smallest side may not stand: rest on 110 x 25
  EXPECT_EQ(resting_footprint(t), (std::array<int, 3>{110, 25, 43}));
  t.may_be_vertical = {true, false, false};
  EXPECT_EQ(resting_footprint(t), (std::array<int, 3>{43, 25, 110}));
}

TEST(Stream, SameSeedSameBytesOtherSeedOtherOrderSameMultiset) {
  const Problem p = generate_br_problem(3, 17);
  auto csv = [&](std::uint64_t seed) {
    std::ostringstream out;
    write_stream_csv_header(out);
    write_stream_csv_rows(out, make_stream(p, "BR3", StreamOrder::shuffled, seed));
    return out.str();
  };
  EXPECT_EQ(csv(1), csv(1));
  EXPECT_NE(csv(1), csv(2));
  auto multiset = [&](std::uint64_t seed) {
    std::map<std::array<int, 4>, int> m;
    for (const auto& it : make_stream(p, "BR3", StreamOrder::shuffled, seed).items)
      ++m[{it.type, static_cast<int>(it.length_um / 1000), static_cast<int>(it.width_um / 1000), static_cast<int>(it.height_um / 1000)}];
    return m;
  };
  EXPECT_EQ(multiset(1), multiset(2));
  const ItemStream s = make_stream(p, "BR3", StreamOrder::shuffled, 1);
  EXPECT_EQ(static_cast<std::int64_t>(s.items.size()), p.box_count());
  const ItemStream file_order = make_stream(p, "BR3", StreamOrder::file, 1);
  EXPECT_TRUE(std::is_sorted(file_order.items.begin(), file_order.items.end(),
                             [](const StreamItem& a, const StreamItem& b) { return a.type < b.type; }));
}

TEST(Stream, ShuffleIsPinnedAcrossPlatforms) {
  // The arrival order depends only on graspack's own PRNG; pin a few items so
  // a change of the derivation cannot pass unnoticed.
  const ItemStream s = make_stream(generate_br_problem(1, 1), "BR1", StreamOrder::shuffled, 1);
  std::ostringstream out;
  write_stream_csv_rows(out, s);
  std::istringstream in(out.str());
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "BR1,1,1,0,2,110,43,25");
}

TEST(Stream, CsvRoundTripAndErrors) {
  const ItemStream s = make_stream(generate_br_problem(2, 5), "BR2", StreamOrder::shuffled, 9);
  std::ostringstream out;
  write_stream_csv_header(out);
  write_stream_csv_rows(out, s);
  const auto back = read_stream_csv(TextFile::from_string("s.csv", out.str()), 587'000, 233'000);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].items.size(), s.items.size());
  EXPECT_EQ(back[0].stream_seed, 9u);
  EXPECT_EQ(back[0].items.back().length_um, s.items.back().length_um);
  const std::string head = "class,problem,stream_seed,seq,type,length_mm,width_mm,height_mm\n";
  auto err = [&](const std::string& body) {
    try {
      read_stream_csv(TextFile::from_string("s.csv", head + body), 587'000, 233'000);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(err("BR1,1,1,0,1,nan,50,20\n"), "s.csv:2: column 'length_mm': 'nan' is not a finite number");
  EXPECT_EQ(err("BR1,1,1,0,1,0,50,20\n"), "s.csv:2: column 'length_mm': 0 mm is outside 0.001..1000000 mm");
  EXPECT_EQ(err("BR1,1,1,0,1,60,50,20\nBR1,1,1,0,1,60,50,20\n"),
            "s.csv:3: column 'seq': 0 appears twice in stream BR1 problem 1 (also line 2)");
  EXPECT_EQ(err("BR1,1,1,0,1,\"60,50,20\n"), "s.csv:2: malformed CSV: a quoted field is never closed");
  EXPECT_EQ(err("BR1,1,1,0,1,6\"0,50,20\n").substr(0, 24), "s.csv:2: malformed CSV: ");
  EXPECT_EQ(err(""), "s.csv:2: stream file has a header but no items");
}

// A user's own item list as a spreadsheet or pandas writes it: only the two
// footprint columns, decimals, quotes, a byte-order mark, CRLF, either side first.
TEST(Stream, ReadsAMinimalHandWrittenFile) {
  const std::string text =
      "\xEF\xBB\xBFlength_mm,width_mm\r\n"
      "120.0,80\r\n"
      "\"50.25\",\"70.5\"\r\n"
      "\r\n"
      "  33.3335 , 10\r\n";
  const auto s = read_stream_csv(TextFile::from_string("my items.csv", text), 300'000, 200'000);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].label, "my_items");
  EXPECT_EQ(s[0].problem, 1);
  EXPECT_EQ(s[0].tray_length_um, 300'000);
  ASSERT_EQ(s[0].items.size(), 3u);
  EXPECT_EQ(s[0].items[0].length_um, 120'000);
  EXPECT_EQ(s[0].items[0].width_um, 80'000);
  EXPECT_EQ(s[0].items[1].length_um, 70'500);  // swapped: the longer side is the length
  EXPECT_EQ(s[0].items[1].width_um, 50'250);
  EXPECT_EQ(s[0].items[2].length_um, 33'334);  // rounded to the micrometre
  EXPECT_EQ(s[0].items[2].line, 5);
  EXPECT_EQ(s[0].items[2].seq, 2);
}

TEST(Stream, OptionalColumnsGroupAndOrderItems) {
  const std::string text =
      "problem,seq,id,length_mm,width_mm\n"
      "2,10,7,40,30\n"
      "2,5,8,50,30\n"
      "3,1,9,60,30\n";
  const auto s = read_stream_csv(TextFile::from_string("x.csv", text), 300'000, 200'000);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].problem, 2);
  ASSERT_EQ(s[0].items.size(), 2u);
  EXPECT_EQ(s[0].items[0].length_um, 50'000);  // seq 5 arrives before seq 10
  EXPECT_EQ(s[0].items[0].type, 8);
  EXPECT_EQ(s[0].items[0].seq, 0);
  EXPECT_EQ(s[1].items[0].type, 9);
  try {
    read_stream_csv(TextFile::from_string("x.csv", "type,id,length_mm,width_mm\n1,1,2,2\n"), 300'000, 200'000);
    ADD_FAILURE() << "type and id together were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "x.csv:1: columns 'type' and 'id' name the same thing: give one of them");
  }
  try {
    read_stream_csv(TextFile::from_string("x.csv", "length_mm\n1\n"), 300'000, 200'000);
    ADD_FAILURE() << "a file without width_mm was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "x.csv:1: missing column 'width_mm' in the header");
  }
}
