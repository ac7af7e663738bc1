#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graspack/io/atomic_file.hpp"
#include "graspack/io/csv.hpp"
#include "graspack/io/error.hpp"
#include "graspack/io/journal.hpp"
#include "graspack/io/text.hpp"

using namespace graspack::io;

TEST(TextFile, SplitsOnTabsSpacesAndCrlfAndKeepsLineNumbers) {
  const TextFile f = TextFile::from_string("t.txt", " 1\t 2\r\n\r\n  3   4 5\r\n6");
  ASSERT_EQ(f.lines().size(), 3u);
  EXPECT_EQ(f.lines()[0].number, 1);
  EXPECT_EQ(f.lines()[0].fields, (std::vector<std::string_view>{"1", "2"}));
  EXPECT_EQ(f.lines()[1].number, 3);
  EXPECT_EQ(f.lines()[1].fields.size(), 3u);
  EXPECT_EQ(f.lines()[2].fields, (std::vector<std::string_view>{"6"}));
  EXPECT_EQ(f.end_line(), 5);  // the line after "6", which has no newline
}

TEST(TextFile, ViewsSurviveMovesOfShortFiles) {
  std::vector<TextFile> files;
  for (int i = 0; i < 20; ++i) files.push_back(TextFile::from_string("s", "ab cd"));  // SSO-sized text
  for (const auto& f : files) EXPECT_EQ(f.lines()[0].fields[1], "cd");
}

TEST(ParseInt, RejectsGarbageAndRangeWithFileAndLine) {
  EXPECT_EQ(parse_int("42", 0, 100, "f", 3, "count"), 42);
  try {
    parse_int("4x2", 0, 100, "f.txt", 3, "count");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.txt:3: count: expected an integer, got '4x2'");
  }
  EXPECT_THROW(parse_int("101", 0, 100, "f", 1, "n"), InputError);
  EXPECT_THROW(parse_int("99999999999999999999", 0, 100, "f", 1, "n"), InputError);
  EXPECT_THROW(parse_int("", 0, 100, "f", 1, "n"), InputError);
}

TEST(ParseDouble, RejectsNanAndInfinity) {
  EXPECT_DOUBLE_EQ(parse_double("2.5", 0, 10, "f", 1, "x"), 2.5);
  EXPECT_THROW(parse_double("nan", -1e9, 1e9, "f", 1, "x"), InputError);
  EXPECT_THROW(parse_double("inf", -1e9, 1e9, "f", 1, "x"), InputError);
  EXPECT_THROW(parse_double("1e400", -1e9, 1e9, "f", 1, "x"), InputError);
}

TEST(Csv, WriterAndTableRoundTrip) {
  std::ostringstream out;
  CsvWriter w(out, {"name", "n", "x"});
  w.row("a", 1, 0.25);
  w.row(std::string("b"), -2, 1e-7);
  EXPECT_EQ(out.str(), "name,n,x\na,1,0.25\nb,-2,1e-07\n");
  const CsvTable t = CsvTable::parse(TextFile::from_string("t.csv", out.str()), {"name", "x"});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.text(1, "name"), "b");
  EXPECT_EQ(t.integer(1, "n", -5, 5), -2);
  EXPECT_DOUBLE_EQ(t.number(0, "x", 0, 1), 0.25);
  EXPECT_EQ(t.line_of(1), 3);
}

TEST(Csv, WriterQuotesFieldsTheReaderReadsBackWhole) {
  std::ostringstream out;
  CsvWriter w(out, {"a", "b"});
  w.row("x,y", "say \"hi\"");
  w.row_cells({"plain", "two\nlines"});
  EXPECT_EQ(out.str(), "a,b\n\"x,y\",\"say \"\"hi\"\"\"\nplain,\"two\nlines\"\n");
  const CsvTable t = CsvTable::parse(TextFile::from_string("q.csv", out.str()), {"a", "b"});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.text(0, "a"), "x,y");
  EXPECT_EQ(t.text(0, "b"), "say \"hi\"");
  EXPECT_EQ(t.text(1, "b"), "two\nlines");
}

TEST(Csv, TableNamesMissingColumnAndRaggedRow) {
  try {
    CsvTable::parse(TextFile::from_string("t.csv", "a,b\n1,2\n"), {"c"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:1: missing column 'c' in the header");
  }
  try {
    CsvTable::parse(TextFile::from_string("t.csv", "a,b\n1,2\n3\n"), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:3: expected 2 comma-separated fields as in the header, got 1");
  }
}

TEST(AtomicFile, NothingAppearsUntilCommitAndAbandonedWritesVanish) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "graspack_atomic_test";
  fs::remove_all(dir);
  const std::string path = (dir / "sub" / "out.csv").string();
  {
    AtomicFile f(path, Overwrite::refuse);
    f.stream() << "partial";
    EXPECT_FALSE(fs::exists(dir));  // not even the folder: a refused run changes nothing
  }  // destroyed without commit, as when an exception unwinds
  EXPECT_FALSE(fs::exists(dir));
  write_file_atomically(path, "whole\n", Overwrite::refuse);
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "sub"), fs::directory_iterator{}), 1);  // no temporary left
  fs::remove_all(dir);
}

TEST(AtomicFile, ATemporaryNameIsNeverWrittenThroughALink) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "graspack_link_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string victim = (dir / "victim.txt").string();
  std::ofstream(victim) << "keep\n";
  const std::string planted = (dir / ".out.csv.1234.tmp").string();
  fs::create_symlink(victim, planted);
  errno = 0;
  EXPECT_LT(create_exclusive(planted), 0);
  EXPECT_EQ(errno, EEXIST);
  const fs::path dangling = dir / ".out.csv.5678.tmp";
  fs::create_symlink(dir / "nothing_yet", dangling);
  EXPECT_LT(create_exclusive(dangling.string()), 0);  // not even creating the link's target
  EXPECT_FALSE(fs::exists(dir / "nothing_yet"));
  // Two outputs of one process get unrelated names, so none can be planted ahead.
  write_file_atomically((dir / "out.csv").string(), "a\n", Overwrite::refuse);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.csv")));
  std::ifstream in(victim);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "keep");
  fs::remove_all(dir);
}

TEST(OutputSet, AFailingOutputLeavesEveryOtherAsItWas) {
  namespace fs = std::filesystem;
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = fs::temp_directory_path() / "graspack_outputset_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string kept = (dir / "kept.csv").string();
  std::ofstream(kept) << "old\n";
  OutputSet set(Overwrite::replace);
  set.add(kept, "new\n");
  set.add((dir / "fresh" / "made.csv").string(), "x\n");
  set.add("/dev/full", "lost\n");
  EXPECT_THROW(set.commit(), InputError);
  std::ifstream in(kept);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "old");
  EXPECT_FALSE(fs::exists(dir / "fresh"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

namespace {
std::string slurp_first_line(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}
}  // namespace

TEST(AtomicFile, ExistingOutputsAreKeptUnlessOverwriteIsAllowed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "graspack_overwrite_test";
  fs::remove_all(dir);
  const std::string path = (dir / "out.csv").string();
  write_file_atomically(path, "good\n", Overwrite::refuse);
  EXPECT_THROW(write_file_atomically(path, "other\n", Overwrite::refuse), InputError);
  EXPECT_THROW(check_writable(path, Overwrite::refuse), InputError);
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "good");
  EXPECT_NO_THROW(write_file_atomically(path, "new\n", Overwrite::replace));
  EXPECT_EQ(slurp_first_line(path), "new");
  fs::remove_all(dir);
}

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
}  // namespace

TEST(Journal, KeepsWholeRecordsDropsATornTailAndResumesAfterIt) {
  namespace fs = std::filesystem;
  const std::string path = (fs::temp_directory_path() / "graspack_journal_test.journal").string();
  {
    JournalWriter w = JournalWriter::create(path, "exp:1 shard 1/1");
    w.write(3, {{"a,1", "a,2"}, {"s,1"}});
    w.write(0, {{"b,1"}, {}});
  }
  const std::string whole = slurp(path);
  spit(path, whole + "R 7 2\n0 c,1\n");  // killed inside a record
  JournalContents j = read_journal(path, 2);
  EXPECT_EQ(j.identity, "exp:1 shard 1/1");
  ASSERT_EQ(j.cells.size(), 2u);
  EXPECT_EQ(j.cells[3][0], (std::vector<std::string>{"a,1", "a,2"}));
  EXPECT_EQ(j.cells[3][1], (std::vector<std::string>{"s,1"}));
  EXPECT_TRUE(j.cells[0][1].empty());
  EXPECT_TRUE(j.torn_tail);
  EXPECT_EQ(j.valid_bytes, whole.size());
  {
    JournalWriter w = JournalWriter::resume(path, j.valid_bytes);
    w.write(7, {{"c,1"}, {"s,7"}});
  }
  j = read_journal(path, 2);
  EXPECT_FALSE(j.torn_tail);
  EXPECT_EQ(j.cells.size(), 3u);
  EXPECT_EQ(j.cells[7][1], (std::vector<std::string>{"s,7"}));
  // A kill tears only the end; damage inside is reported with its line.
  std::string bad = slurp(path);
  bad.replace(bad.find("E 3"), 3, "E 9");
  spit(path, bad);
  try {
    (void)read_journal(path, 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("corrupt journal"), std::string::npos);
  }
  spit(path, "something else\n");
  EXPECT_THROW((void)read_journal(path, 2), InputError);
  fs::remove(path);
}
