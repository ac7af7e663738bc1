// Properties of the stream file format, checked by rapidcheck on random
// streams (shrunk to a minimal counterexample on failure): what graspack
// writes it reads back exactly, to the micrometre, and millimetre text
// round-trips through the micrometre integers.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <sstream>

#include "graspack/instances/stream.hpp"
#include "graspack/io/units.hpp"

using namespace graspack;

RC_GTEST_PROP(StreamProperty, WrittenStreamsReadBackExactly, ()) {
  const auto sides = *rc::gen::container<std::vector<std::pair<std::int64_t, std::int64_t>>>(
      rc::gen::pair(rc::gen::inRange<std::int64_t>(1, 1'000'000'001), rc::gen::inRange<std::int64_t>(1, 1'000'000'001)));
  RC_PRE(!sides.empty());
  instances::ItemStream s;
  s.label = "p";
  s.problem = *rc::gen::inRange(1, 100'001);
  s.stream_seed = *rc::gen::inRange<std::uint64_t>(0, 1'000'000);
  for (std::size_t i = 0; i < sides.size(); ++i)
    s.items.push_back({static_cast<int>(i), 1, std::max(sides[i].first, sides[i].second),
                       std::min(sides[i].first, sides[i].second), 0, 0});
  std::ostringstream out;
  instances::write_stream_csv_header(out);
  instances::write_stream_csv_rows(out, s);
  const auto back = instances::read_stream_csv(io::TextFile::from_string("p.csv", out.str()), 1, 1);
  RC_ASSERT(back.size() == 1u);
  RC_ASSERT(back[0].problem == s.problem);
  RC_ASSERT(back[0].stream_seed == s.stream_seed);
  RC_ASSERT(back[0].items.size() == s.items.size());
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    RC_ASSERT(back[0].items[i].length_um == s.items[i].length_um);
    RC_ASSERT(back[0].items[i].width_um == s.items[i].width_um);
    RC_ASSERT(back[0].items[i].seq == static_cast<int>(i));
  }
}

RC_GTEST_PROP(StreamProperty, MillimetreTextRoundTripsThroughMicrometres, ()) {
  const auto um = *rc::gen::inRange<std::int64_t>(-1'000'000'000'000, 1'000'000'000'001);
  const std::string text = io::format_um_as_mm(um);
  RC_ASSERT(io::parse_mm_to_um(text, INT64_MIN, INT64_MAX, "x", 1, "value") == um);
}

RC_GTEST_PROP(StreamProperty, EitherSideFirstGivesTheSameFootprint, (bool swap)) {
  const auto a = *rc::gen::inRange<std::int64_t>(1, 1'000'000);
  const auto b = *rc::gen::inRange<std::int64_t>(1, 1'000'000);
  const std::string row = swap ? io::format_um_as_mm(b) + "," + io::format_um_as_mm(a)
                               : io::format_um_as_mm(a) + "," + io::format_um_as_mm(b);
  const auto s = instances::read_stream_csv(io::TextFile::from_string("x.csv", "length_mm,width_mm\n" + row + "\n"), 1, 1);
  RC_ASSERT(s.at(0).items.at(0).length_um == std::max(a, b));
  RC_ASSERT(s.at(0).items.at(0).width_um == std::min(a, b));
}
