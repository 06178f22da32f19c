#include "visemelab/stations/messages.hpp"

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"

namespace vl::stations {
namespace {

using Kind = runner::GroupDirective::Kind;
using Phase = runner::GroupStatus::Phase;

TEST(StationMessages, EveryMessageRoundTripsThroughItsWireText) {
  Hello h;
  h.who = {"P02", "B", 1, "abc", 6, {{1, "answered"}, {2, "timeout"}}};
  h.station = "s12-34";
  const auto hello = std::get<Hello>(decode_station_message(encode(h)));
  EXPECT_EQ(hello.who.participant, "P02");
  EXPECT_EQ(hello.who.group, "B");
  EXPECT_EQ(hello.who.trials, 6);
  EXPECT_EQ(hello.who.settled, h.who.settled);
  EXPECT_EQ(hello.station, "s12-34");

  const auto status = std::get<Status>(decode_station_message(encode(Status{"P02", {Phase::committed, 4, "answered"}})));
  EXPECT_EQ(status.status, (runner::GroupStatus{Phase::committed, 4, "answered"}));
  const auto ping = std::get<Ping>(decode_station_message(encode(Ping{7, 12.25})));
  EXPECT_EQ(ping.ping_id, 7);
  EXPECT_EQ(ping.station_s, 12.25);

  Directive d{"c1", Kind::start, 3, 100.5, 20, {1, 2}};
  const auto back = std::get<Directive>(decode_coordinator_message(encode(d)));
  EXPECT_EQ(back.kind, Kind::start);
  EXPECT_EQ(back.trial_index, 3);
  EXPECT_EQ(back.at_s, 100.5);
  EXPECT_EQ(back.absent, (std::vector<int>{1, 2}));
  const auto pong = std::get<Pong>(decode_coordinator_message(encode(Pong{"c1", 7, 1.5, 2.5})));
  EXPECT_EQ(pong.coordinator_s, 2.5);
  EXPECT_EQ(std::get<Refused>(decode_coordinator_message(encode(Refused{"c1", "no"}))).message, "no");
  EXPECT_EQ(std::get<Welcome>(decode_coordinator_message(encode(Welcome{"c1", 30, "wait"}))).away_policy, "wait");
}

TEST(StationMessages, MalformedMessagesAreRefusedNamingWhatIsWrong) {
  auto problem = [](const std::string& text) {
    try {
      decode_station_message(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem("{").find("not a JSON object"), std::string::npos);
  EXPECT_NE(problem(R"({"format":"other.v1","type":"ping"})").find("format 'other.v1'"), std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"dance"})").find("unknown station message type"),
            std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"ping","ping_id":1})").find("'station_s' is missing"),
            std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"ping","ping_id":1e300,"station_s":1})")
                .find("'ping_id' has the wrong type"),
            std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"ping","ping_id":1.5,"station_s":1})")
                .find("'ping_id' has the wrong type"),
            std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"hello","participant":"P1","group":"A","session":1,)"
                    R"("plan_sha256":"x","trials":3,"settled":{"a":1},"station":"s1"})")
                .find("'settled' has the wrong type"),
            std::string::npos);
  EXPECT_NE(problem(R"({"format":"visemelab.stations.v1","type":"status","participant":"P1","phase":"dozing",)"
                    R"("trial_index":1,"outcome":""})")
                .find("unknown value 'dozing'"),
            std::string::npos);
}

}  // namespace
}  // namespace vl::stations
