// The ULog reader (analysis/ulog.h) against pyulog's own expected output for the sample logs in
// tests/data/ulog (copied from PX4/pyulog's test/ folder), against an independent minimal scan of
// the same bytes written here, and against hand-built and damaged files. No tolerances: every
// comparison is exact (text byte for byte, counts, values decoded from the same float32 bits).
#include "analysis/ulog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/ulog_events.h"
#include "common/errors.h"

namespace quadcert::analysis {
namespace {

const std::string kDir = std::string(QUADCERT_SOURCE_DIR) + "/tests/data/ulog/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- a tiny ULog writer for hand-built files ----
struct Builder {
  std::string out;
  explicit Builder(std::uint64_t t0 = 1000, bool flags = true, std::uint8_t incompat0 = 0) {
    out.append("\x55\x4c\x6f\x67\x01\x12\x35", 7);
    out.push_back('\x01');
    put64(t0);
    if (flags) {
      std::string p(40, '\0');
      p[8] = static_cast<char>(incompat0);
      msg('B', p);
    }
  }
  void put16(std::uint16_t v) { out.append(reinterpret_cast<const char*>(&v), 2); }
  void put64(std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }
  std::size_t msg(char type, const std::string& payload) {
    const std::size_t at = out.size();
    put16(static_cast<std::uint16_t>(payload.size()));
    out.push_back(type);
    out += payload;
    return at;
  }
  void format(const std::string& f) { msg('F', f); }
  void info(const std::string& type_key, const std::string& value) {
    msg('I', std::string(1, static_cast<char>(type_key.size())) + type_key + value);
  }
  void param_float(const std::string& name, float v) {
    const std::string key = "float " + name;
    msg('P', std::string(1, static_cast<char>(key.size())) + key + std::string(reinterpret_cast<const char*>(&v), 4));
  }
  void add(std::uint8_t multi_id, std::uint16_t msg_id, const std::string& name) {
    std::string p(1, static_cast<char>(multi_id));
    p.append(reinterpret_cast<const char*>(&msg_id), 2);
    msg('A', p + name);
  }
  std::size_t data(std::uint16_t msg_id, const std::string& body) {
    return msg('D', std::string(reinterpret_cast<const char*>(&msg_id), 2) + body);
  }
  template <class T>
  static std::string bytes(T v) {
    return std::string(reinterpret_cast<const char*>(&v), sizeof v);
  }
};

bool error_says(const std::string& bytes, const std::string& what) {
  try {
    parse_ulog(bytes);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    return std::string(e.what()).find(what) != std::string::npos;
  }
  ADD_FAILURE() << "no InputError; expected one saying '" << what << "'";
  return false;
}

// ---- the samples against pyulog's expected output ----

class UlogSample : public ::testing::TestWithParam<std::string> {};

TEST_P(UlogSample, MessagesTextEqualsPyulogsExactly) {
  const std::string name = GetParam();
  UlogReadOptions options;
  if (name == "sample_logging_tagged_and_default_params") {
    // this log has events but no definitions: pyulog downloads PX4's all_events.json.xz; we use the
    // definitions embedded in another PX4 log of that era instead (they define the event it logs)
    options.default_event_definitions = embedded_event_definitions(read_ulog(kDir + "sample_px4_events.ulg"));
    ASSERT_FALSE(options.default_event_definitions.empty());
  }
  const UlogFile f = read_ulog(kDir + name + ".ulg", options);
  EXPECT_EQ(messages_text(f), slurp(kDir + name + "_messages.txt"));
  EXPECT_FALSE(f.corrupt);
  for (const auto& w : f.warnings) ADD_FAILURE() << "warning at offset " << w.offset << ": " << w.text;
}

INSTANTIATE_TEST_SUITE_P(Ulog, UlogSample,
                         ::testing::Values("sample_log_small", "sample_px4_events",
                                           "sample_logging_tagged_and_default_params", "sample_appended_multiple"));

TEST(UlogInfo, AppendedMultipleInfoTextEqualsPyulogsExactly) {
  // exact, including the Python reprs of the info values and the info-multiple lists
  const UlogFile f = read_ulog(kDir + "sample_appended_multiple.ulg");
  const std::string expected = slurp(kDir + "sample_appended_multiple_info.txt");
  const std::string got = info_text(f, true);
  EXPECT_EQ(got, expected);
  // line by line as well, so that a difference is readable
  std::istringstream a(got), b(expected);
  std::string la, lb;
  int line = 0;
  while (std::getline(b, lb)) {
    ++line;
    ASSERT_TRUE(std::getline(a, la)) << "missing line " << line;
    ASSERT_EQ(la.substr(0, 300), lb.substr(0, 300)) << "line " << line;
  }
  EXPECT_EQ(f.incompat_flags[0], 1);
  EXPECT_EQ(f.appended_offsets, (std::array<std::uint64_t, 3>{434369, 451825, 469281}));
}

TEST(UlogInfo, NonVerboseListsInfoMultipleCounts) {
  const UlogFile f = read_ulog(kDir + "sample_appended_multiple.ulg");
  const std::string text = info_text(f, false);
  EXPECT_NE(text.find("Info Multiple Messages: [hardfault_plain: 3]\n"), std::string::npos);
  EXPECT_EQ(text.find("perf_counter"), std::string::npos);
}

// ---- sample_log_small against an independent scan ----

struct Scan {
  std::map<std::uint16_t, std::pair<std::string, int>> subs;
  std::map<std::uint16_t, std::size_t> count;
  std::map<std::uint16_t, std::size_t> payload;  // D payload size minus msg_id (same for all)
};
Scan scan(const std::string& b) {
  Scan s;
  std::size_t pos = 16;
  while (pos + 3 <= b.size()) {
    std::uint16_t size;
    std::memcpy(&size, b.data() + pos, 2);
    const char type = b[pos + 2];
    const char* p = b.data() + pos + 3;
    if (pos + 3 + size > b.size()) break;
    std::uint16_t id;
    if (type == 'A') {
      std::memcpy(&id, p + 1, 2);
      s.subs[id] = {std::string(p + 3, size - 3), static_cast<std::uint8_t>(p[0])};
    } else if (type == 'D') {
      std::memcpy(&id, p, 2);
      ++s.count[id];
      s.payload[id] = size - 2u;
    }
    pos += 3 + size;
  }
  return s;
}

TEST(UlogTopics, SmallLogCountsAndSizesMatchAnIndependentScan) {
  const std::string bytes = slurp(kDir + "sample_log_small.ulg");
  const UlogFile f = parse_ulog(bytes);
  const Scan s = scan(bytes);
  ASSERT_EQ(f.topics.size(), s.subs.size());  // no (name, multi_id) subscribed twice in this log
  std::size_t checked = 0;
  for (const auto& [id, key] : s.subs) {
    const UlogTopic* t = f.topic(key.first, key.second);
    ASSERT_NE(t, nullptr) << key.first;
    auto c = s.count.find(id);
    EXPECT_EQ(t->size(), c == s.count.end() ? 0u : c->second) << key.first;
    if (c != s.count.end()) {
      EXPECT_EQ(t->message_size, s.payload.at(id)) << key.first;  // PX4 writes no trailing padding
      for (const auto& col : t->columns) EXPECT_EQ(col.size(), t->size()) << key.first;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
  const UlogTopic* att = f.topic("vehicle_attitude");
  ASSERT_NE(att, nullptr);
  EXPECT_GT(att->size(), 1000u);
  EXPECT_TRUE(att->timestamps_monotone);
  for (const char* q : {"q[0]", "q[1]", "q[2]", "q[3]"}) {
    const auto* col = att->column(q);
    ASSERT_NE(col, nullptr) << q;
    EXPECT_EQ(col->size(), att->size());
  }
  EXPECT_EQ(att->column("q[4]"), nullptr);
  EXPECT_EQ(att->field_names.front(), "timestamp");
  // unit quaternions, to the float32 precision they were logged with
  constexpr double kFloat32NormTol = 1e-5;  // |q|² of float32 components: ~1e-7 rounding, with margin
  for (std::size_t k = 0; k < att->size(); ++k) {
    double n = 0;
    for (int i = 0; i < 4; ++i) n += std::pow((*att->column("q[" + std::to_string(i) + "]"))[k], 2);
    ASSERT_NEAR(n, 1.0, kFloat32NormTol) << k;
  }
  const auto* ts = att->column("timestamp");
  ASSERT_NE(ts, nullptr);
  EXPECT_EQ((*ts)[0], static_cast<double>(att->timestamp[0]));
  EXPECT_EQ(f.dropouts.size(), 1u);
  EXPECT_EQ(f.dropouts[0].duration_ms, 30);
  EXPECT_EQ(f.sync_count, 12u);
  // the nested, padded esc_status format: pyulog's names, padding not a column
  const UlogTopic* esc = f.topic("esc_status");
  if (esc != nullptr) {
    bool has_nested = false;
    for (const auto& n : esc->field_names) {
      EXPECT_EQ(n.find("_padding"), std::string::npos) << n;
      has_nested |= n.rfind("esc[0].", 0) == 0;
    }
    EXPECT_TRUE(has_nested);
  }
}

TEST(UlogParameters, KnownInitialValues) {
  // values read with a separate Python script straight from the 'P' messages (float32 bits)
  const UlogFile small = read_ulog(kDir + "sample_log_small.ulg");
  EXPECT_EQ(small.parameters.size(), 980u);
  EXPECT_EQ(small.parameter("MC_ROLL_P"), 6.5);
  EXPECT_EQ(small.parameter("MC_PITCHRATE_P"), static_cast<double>(0.15f));
  EXPECT_EQ(small.parameter("SYS_AUTOSTART"), 13014);
  EXPECT_EQ(small.parameter("MPC_XY_VEL_MAX"), 3.5);
  EXPECT_EQ(small.parameter("ASPD_BETA_NOISE"), static_cast<double>(0.3f));
  EXPECT_FALSE(small.parameter("NO_SUCH_PARAM").has_value());
  EXPECT_EQ(small.parameters.front().name, "ASPD_BETA_GATE");
  EXPECT_TRUE(small.parameters.front().is_integer);
  const UlogFile app = read_ulog(kDir + "sample_appended_multiple.ulg");
  EXPECT_EQ(app.parameters.size(), 750u);
  EXPECT_EQ(app.parameter("SYS_AUTOSTART"), 4001);
  EXPECT_EQ(app.parameter("MC_YAWRATE_I"), static_cast<double>(0.1f));
  EXPECT_EQ(app.parameter("BAT_A_PER_V"), static_cast<double>(26.4f));
  EXPECT_EQ(app.info.at("ver_sw_release"), "17170432");
  EXPECT_EQ(app.info.at("sys_name"), "PX4");
}

TEST(UlogParameters, TaggedLogHasDefaultsAndTaggedMessages) {
  const UlogFile f = read_ulog(kDir + "sample_logging_tagged_and_default_params.ulg");
  EXPECT_EQ(f.compat_flags[0] & 1, 1);  // DEFAULT_PARAMETERS
  ASSERT_EQ(f.default_parameters.size(), 44u);
  EXPECT_EQ(f.default_parameters[0].name, "BAT1_N_CELLS");
  EXPECT_EQ(f.default_parameters[0].default_types, 1);
  EXPECT_TRUE(f.default_parameters[0].is_integer);
  EXPECT_EQ(f.default_parameters[0].value, 0);
  EXPECT_EQ(f.default_parameters[2].name, "CAL_ACC0_PRIO");
  EXPECT_EQ(f.default_parameters[2].default_types, 3);
  EXPECT_EQ(f.default_parameters[2].value, -1);
  int tagged = 0, untagged = 0;
  for (const auto& m : f.messages) {
    if (m.tag >= 0) {
      ++tagged;
      EXPECT_EQ(m.tag, 1);
      EXPECT_EQ(m.text, "tagged message test");
      EXPECT_EQ(m.level_name, "INFO");
      EXPECT_EQ(m.timestamp, 280000u);
    } else {
      ++untagged;
    }
  }
  EXPECT_EQ(tagged, 3);
  EXPECT_EQ(untagged, 4);
}

TEST(UlogEvents, WithoutDefinitionsAnEventIsUnknown) {
  const UlogFile f = read_ulog(kDir + "sample_logging_tagged_and_default_params.ulg");
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0].text.rfind("[Unknown event with ID ", 0), 0u) << f.events[0].text;
  const std::string text = messages_text(f);
  EXPECT_NE(text.find("0:00:00 INFO: [Unknown event with ID "), std::string::npos) << text;
  // decode_events off: no events, the '\t' message is still dropped (a PX4 log)
  UlogReadOptions off;
  off.decode_events = false;
  const UlogFile g = read_ulog(kDir + "sample_logging_tagged_and_default_params.ulg", off);
  EXPECT_TRUE(g.events.empty());
  EXPECT_EQ(messages_text(g).find('\t'), std::string::npos);
}

TEST(UlogEvents, EmbeddedDefinitionsDecodeArgumentsAndUnits) {
  const UlogFile f = read_ulog(kDir + "sample_px4_events.ulg");
  const std::string json = embedded_event_definitions(f);
  ASSERT_FALSE(json.empty());
  const auto defs = UlogEventDefinitions::parse(json);
  EXPECT_GT(defs.size(), 300u);
  bool rtl = false, takeoff_alt = false;
  for (const auto& e : f.events) {
    rtl |= e.text == "RTL: start return at 491 m (3 m above destination)";
    takeoff_alt |= e.text == "Using default takeoff altitude: 2.50 m";
  }
  EXPECT_TRUE(rtl);
  EXPECT_TRUE(takeoff_alt);
  EXPECT_THROW(UlogEventDefinitions::parse("{\"version\": 0}"), InputError);
  EXPECT_THROW(UlogEventDefinitions::parse("not json"), InputError);
  EXPECT_THROW(xz_decompress("\xFD" "7zXZ garbage"), InputError);
}

TEST(UlogEvents, MessageFormattingLikeLibevents) {
  // one component, one enum, messages exercising escapes, profiles, units and precision
  const std::string json = R"({"version": 2, "components": {"1": {"namespace": "px4",
    "enums": {"mode_t": {"type": "uint8_t", "entries": {"0": {"name": "a", "description": "Manual"},
                                                         "2": {"name": "b", "description": "Hold"}}},
              "bits_t": {"type": "uint8_t", "is_bitfield": true, "separator": ", ",
                         "entries": {"1": {"name": "x", "description": "X"}, "4": {"name": "z", "description": "Z"}}}},
    "event_groups": {"default": {"events": {
      "1": {"name": "e1", "message": "  Alt {1:.2m_v}, speed {2:.1m/s}, mode {3}, raw {4}  ",
            "arguments": [{"type": "float"}, {"type": "float"}, {"type": "mode_t"}, {"type": "int16_t"}]},
      "2": {"name": "e2", "message": "a\\{1\\} <profile name=\"dev\">dev {1}</profile><profile name=\"!dev\">normal</profile> <param>P_X</param> <b>gone</b> {9} {1:x}",
            "arguments": [{"type": "px4::bits_t"}]}}},
     "health": {"events": {"3": {"name": "e3", "message": "hidden"}}}}}}})";
  const auto defs = UlogEventDefinitions::parse(json);
  EXPECT_EQ(defs.size(), 3u);
  std::uint8_t args[25] = {};
  const float alt = 12.345f, speed = 2.25f;
  std::memcpy(args, &alt, 4);
  std::memcpy(args + 4, &speed, 4);
  args[8] = 2;
  const std::int16_t raw = -7;
  std::memcpy(args + 9, &raw, 2);
  auto e1 = defs.decode((1u << 24) | 1, args, sizeof args);
  ASSERT_TRUE(e1.has_value());
  EXPECT_EQ(e1->group, "default");
  // Python: '{:.1f}'.format(2.25) == '2.2' (round half to even on the exact binary value)
  EXPECT_EQ(e1->message, "Alt 12.35 m, speed 2.2 m/s, mode Hold, raw -7");
  args[0] = 5;  // bits 0 and 2
  auto e2 = defs.decode((1u << 24) | 2, args, sizeof args);
  ASSERT_TRUE(e2.has_value());
  EXPECT_EQ(e2->message, "a{1} dev X, Z P_X  {9} {1:x}");
  auto e3 = defs.decode((1u << 24) | 3, args, sizeof args);
  ASSERT_TRUE(e3.has_value());
  EXPECT_EQ(e3->group, "health");
  EXPECT_FALSE(defs.decode((2u << 24) | 1, args, sizeof args).has_value());
  EXPECT_FALSE(defs.decode((1u << 24) | 1, args, 3).has_value());  // arguments do not fit
}

TEST(UlogRepr, PythonReprs) {
  EXPECT_EQ(python_float_repr(static_cast<double>(0.1f)), "0.10000000149011612");
  EXPECT_EQ(python_float_repr(2.5), "2.5");
  EXPECT_EQ(python_float_repr(491.0), "491.0");
  EXPECT_EQ(python_float_repr(1e-5), "1e-05");
  EXPECT_EQ(python_float_repr(0.0001), "0.0001");
  EXPECT_EQ(python_float_repr(1e16), "1e+16");
  EXPECT_EQ(python_float_repr(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(python_float_repr(-1.5e-7), "-1.5e-07");
  EXPECT_EQ(python_float_repr(0.0), "0.0");
  EXPECT_EQ(python_str_repr("it's"), "\"it's\"");
  EXPECT_EQ(python_str_repr("a\nb\\'\"\x01"), "'a\\nb\\\\\\'\"\\x01'");
  EXPECT_EQ(python_bytes_repr(std::string("\x00\xff" "A", 3)), "b'\\x00\\xffA'");
}

// ---- hand-built files ----

Builder basic() {
  Builder b;
  b.format("pos:uint64_t timestamp;float x;float[2] v;uint8_t flag;uint8_t[3] _padding0;");
  b.info("char[3] sys_name", "abc");
  b.param_float("GAIN", 0.5f);
  return b;
}
std::string pos_body(std::uint64_t t, float x) {
  return Builder::bytes(t) + Builder::bytes(x) + Builder::bytes(1.0f) + Builder::bytes(2.0f) + std::string(1, '\1');
}

TEST(UlogBuilt, FlattensNamesAndDropsPadding) {
  Builder b;
  b.format("inner:float x;uint8_t[2] _padding0;");
  b.format("outer:uint64_t timestamp;inner[2] arr;inner one;uint8_t[3] _padding0;");
  b.add(0, 7, "outer");
  std::string body = Builder::bytes(std::uint64_t{5});
  for (float x : {1.5f, 2.5f, 3.5f}) body += Builder::bytes(x) + std::string(2, '\0');
  b.data(7, body);                           // 26 bytes: trailing padding left out (PX4)
  b.data(7, body + std::string(3, '\0'));    // 29 bytes: with it
  b.data(7, body.substr(0, 20));             // too short: skipped with a warning
  const UlogFile f = parse_ulog(b.out);
  const UlogTopic* t = f.topic("outer");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->field_names, (std::vector<std::string>{"timestamp", "arr[0].x", "arr[1].x", "one.x"}));
  EXPECT_EQ(t->field_types, (std::vector<std::string>{"uint64_t", "float", "float", "float"}));
  EXPECT_EQ(t->message_size, 26u);
  EXPECT_EQ(t->struct_size, 29u);
  ASSERT_EQ(t->size(), 2u);
  EXPECT_EQ((*t->column("arr[1].x"))[1], 2.5);
  EXPECT_EQ((*t->column("one.x"))[0], 3.5);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].text.find("20 bytes"), std::string::npos) << f.warnings[0].text;
  EXPECT_TRUE(f.corrupt);
}

TEST(UlogBuilt, ZeroLengthTopicUnorderedTimestampsAndChanges) {
  Builder b = basic();
  b.add(0, 1, "pos");
  b.add(1, 2, "pos");  // subscribed, never written
  b.data(1, pos_body(3000, 1.0f));
  b.param_float("GAIN", 0.75f);  // a change in the data section
  b.data(1, pos_body(2000, 2.0f));
  const std::size_t dropout = b.msg('O', Builder::bytes(std::uint16_t{12}));
  (void)dropout;
  const UlogFile f = parse_ulog(b.out);
  ASSERT_EQ(f.topics.size(), 2u);
  const UlogTopic* p0 = f.topic("pos", 0);
  const UlogTopic* p1 = f.topic("pos", 1);
  ASSERT_NE(p0, nullptr);
  ASSERT_NE(p1, nullptr);
  EXPECT_EQ(p1->size(), 0u);
  EXPECT_EQ(p1->field_names.size(), 5u);  // timestamp x v[0] v[1] flag
  EXPECT_EQ(p0->timestamp, (std::vector<std::uint64_t>{3000, 2000}));
  EXPECT_FALSE(p0->timestamps_monotone);
  EXPECT_EQ(p0->message_size, 21u);
  EXPECT_EQ(f.last_timestamp, 3000u);
  EXPECT_EQ(f.parameter("GAIN"), 0.5);
  ASSERT_EQ(f.changed_parameters.size(), 1u);
  EXPECT_EQ(f.changed_parameters[0].timestamp, 3000u);
  EXPECT_EQ(f.changed_parameters[0].parameter.value, 0.75);
  ASSERT_EQ(f.dropouts.size(), 1u);
  EXPECT_EQ(f.dropouts[0].duration_ms, 12);
  EXPECT_EQ(f.dropouts[0].timestamp, 3000u);
  EXPECT_EQ(f.info.at("sys_name"), "abc");
  EXPECT_TRUE(f.warnings.empty());
  // info_text lists only topics with data (as pyulog)
  EXPECT_NE(info_text(f).find(" pos (0, 21)"), std::string::npos);
  EXPECT_EQ(info_text(f).find(" pos (1, 21)"), std::string::npos);
}

TEST(UlogBuilt, UnknownMessageTypeIsSkippedWithItsOffset) {
  Builder b = basic();
  b.add(0, 1, "pos");
  const std::size_t at = b.msg('X', "hello");
  b.data(1, pos_body(3000, 1.0f));
  const UlogFile f = parse_ulog(b.out);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0].offset, at);
  EXPECT_NE(f.warnings[0].text.find("unknown message type 'X'"), std::string::npos);
  EXPECT_EQ(f.topic("pos")->size(), 1u);  // parsing went on
  EXPECT_FALSE(f.corrupt);
}

TEST(UlogBuilt, FileErrorsAreInputErrors) {
  EXPECT_TRUE(error_says("", "truncated header"));
  EXPECT_TRUE(error_says(std::string(16, 'x'), "bad magic"));
  EXPECT_TRUE(error_says(Builder(0, true, 0x02).out, "unknown incompat flag bit 1"));
  {
    Builder b(0, false);
    std::string p(40, '\0');
    p[8 + 3] = 0x10;  // incompat_flags[3] bit 4
    b.msg('B', p);
    EXPECT_TRUE(error_says(b.out, "unknown incompat flag bit 28"));
  }
  {
    Builder b;
    b.format("t:uint64_t timestamp;foo_t value;");
    b.add(0, 1, "t");
    EXPECT_TRUE(error_says(b.out, "undefined type 'foo_t'"));
  }
  {
    Builder b;
    b.format("loop:uint64_t timestamp;loop inner;");
    b.add(0, 1, "loop");
    EXPECT_TRUE(error_says(b.out, "recursion"));
  }
  {
    Builder b;  // mutual recursion
    b.format("a:uint64_t timestamp;b x;");
    b.format("b:a y;");
    b.add(0, 1, "a");
    EXPECT_TRUE(error_says(b.out, "recursion"));
  }
  {
    Builder b;  // 17 levels of distinct nested types
    b.format("n0:uint8_t x;");
    for (int i = 1; i <= 17; ++i)
      b.format("n" + std::to_string(i) + ":n" + std::to_string(i - 1) + " c;");
    b.add(0, 1, "n17");
    EXPECT_TRUE(error_says(b.out, "nested deeper than 16"));
  }
  {
    Builder b;  // 2^17 fields from a few bytes of format
    b.format("w:uint8_t[60000] x;");
    b.format("t:w[3] y;");
    b.add(0, 1, "t");
    EXPECT_TRUE(error_says(b.out, "more than 65536 fields"));
  }
  {
    Builder b;  // 60000 fields of a 5000-character name: 300 MB of names from 5 KB
    b.format("t:uint8_t[60000] " + std::string(5000, 'n') + ";");
    b.add(0, 1, "t");
    EXPECT_TRUE(error_says(b.out, "MiB of field names"));
  }
  {
    Builder b;  // empty nested type in nested arrays: bounded work
    b.format("e:");
    b.format("f:e[60000] a;");
    b.format("g:f[60000] b;");
    b.add(0, 1, "g");
    EXPECT_TRUE(error_says(b.out, "too complex"));
  }
  {
    Builder b;
    b.add(0, 1, "nothing");
    EXPECT_TRUE(error_says(b.out, "format is not defined"));
  }
  UlogReadOptions small;
  small.max_bytes = 100;
  try {
    parse_ulog(basic().out + std::string(200, '\0'), small);
    ADD_FAILURE() << "no error for an input above max_bytes";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).field, "ulog");
    EXPECT_EQ(e.problems().at(0).value, "offset 0");
  }
  EXPECT_THROW(read_ulog(kDir + "does_not_exist.ulg"), InputError);
}

// ---- damaged samples ----

TEST(UlogDamaged, TruncatedAtEvery97thByteReturnsOrThrowsInputError) {
  const std::string bytes = slurp(kDir + "sample_px4_events.ulg");
  int parsed = 0, refused = 0;
  for (std::size_t n = 0; n < 20 * 1024; n += 97) {
    try {
      const UlogFile f = parse_ulog(std::string_view(bytes).substr(0, n));
      ++parsed;
      EXPECT_LE(f.warnings.size(), 1u) << n;  // at most the cut message is reported
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cut at " << n << ": " << e.what();
    }
  }
  EXPECT_GT(parsed, 150);
  EXPECT_GE(refused, 1);  // below 16 bytes
}

TEST(UlogDamaged, CorruptSizeEndsOrResyncsKeepingWhatWasRead) {
  const std::string bytes = slurp(kDir + "sample_log_small.ulg");
  const UlogFile whole = parse_ulog(bytes);
  // find the header of the 5000th data message
  std::size_t pos = 16, n_data = 0;
  while (true) {
    std::uint16_t size;
    std::memcpy(&size, bytes.data() + pos, 2);
    if (bytes[pos + 2] == 'D' && ++n_data == 5000) break;
    pos += 3 + size;
  }
  {
    std::string bad = bytes;  // a size that runs past the end of the file
    bad.resize(pos + 1000);
    bad[pos] = '\xff';
    bad[pos + 1] = '\xff';
    const UlogFile f = parse_ulog(bad);
    ASSERT_FALSE(f.warnings.empty());
    EXPECT_EQ(f.warnings.back().offset, pos);
    EXPECT_NE(f.warnings.back().text.find("truncated"), std::string::npos);
    std::size_t total = 0;
    for (const auto& t : f.topics) total += t.size();
    EXPECT_EQ(total, 4999u);
  }
  {
    std::string bad = bytes;  // a wrong size mid-file: the rest is garbage until a sync message
    bad[pos] = static_cast<char>(bad[pos] + 7);
    const UlogFile f = parse_ulog(bad);
    EXPECT_TRUE(f.corrupt);
    EXPECT_FALSE(f.warnings.empty());
    std::size_t total = 0, whole_total = 0;
    for (const auto& t : f.topics) total += t.size();
    for (const auto& t : whole.topics) whole_total += t.size();
    EXPECT_GE(total, 4999u);
    EXPECT_LT(total, whole_total);
    EXPECT_EQ(f.parameters.size(), whole.parameters.size());
  }
  {
    std::string bad = bytes;  // flipped bytes everywhere in the data section: never a crash
    for (std::size_t i = 20000; i < bad.size(); i += 4099) bad[i] = static_cast<char>(~bad[i]);
    const UlogFile f = parse_ulog(bad);
    EXPECT_FALSE(f.warnings.empty());
  }
}

}  // namespace
}  // namespace quadcert::analysis
