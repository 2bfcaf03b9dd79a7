#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include "planning/live_structure.hpp"
#include "planning/truss_graph.hpp"
#include "tests/planning/random_structures.hpp"

using namespace trussmorph::planning;

namespace {

std::size_t anyOf(std::mt19937_64& rng, std::size_t count) { return static_cast<std::size_t>(rng() % count); }

// The plain recompute LiveStructure is checked against: an adjacency_list of the bars left (every
// present bar not in `without`), boost::connected_components over it, then the rules in their
// order. Knows nothing of degrees, ground counts, change journals or removal orders.
Breach recompute(const LiveStructure& s, const std::set<std::size_t>& without, const std::vector<std::size_t>& touching,
                 const std::map<std::size_t, int>& stored, const std::vector<std::size_t>& nodes) {
  std::vector<std::size_t> left;
  for (std::size_t id = 0; id < s.barCount(); ++id) {
    if (s.present(id) && !without.count(id)) left.push_back(id);
  }
  std::set<std::size_t> onLeft;
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> g(s.nodeCount());
  bool grounded = false;
  for (std::size_t id : left) {
    boost::add_edge(s.ends(id).first, s.ends(id).second, g);
    onLeft.insert({s.ends(id).first, s.ends(id).second});
    grounded = grounded || s.bar(id).a.z == 0 || s.bar(id).b.z == 0;
  }
  std::vector<std::size_t> component(s.nodeCount());
  boost::connected_components(g, component.data());
  std::map<std::size_t, std::size_t> barsIn;
  for (std::size_t id : left) ++barsIn[component[s.ends(id).first]];
  if (barsIn.size() > 1) {
    Breach b{Breach::Kind::apart};
    b.components = barsIn.size();
    for (const auto& [c, n] : barsIn) b.largest = std::max(b.largest, n);
    for (std::size_t id : left) {
      if (component[s.ends(id).first] != component[s.ends(left.front()).first]) {
        b.at = id;
        break;
      }
    }
    return b;
  }
  if (left.empty()) return {Breach::Kind::empty};
  if (!grounded) return {Breach::Kind::ungrounded};
  for (std::size_t bar : touching) {
    if (!onLeft.count(s.ends(bar).first) && !onLeft.count(s.ends(bar).second)) return {Breach::Kind::barOff, bar};
  }
  // stored nodes in coordinate order
  std::vector<std::size_t> storedNodes;
  for (const auto& [node, n] : stored) {
    if (n > 0) storedNodes.push_back(node);
  }
  std::sort(storedNodes.begin(), storedNodes.end(), [&](std::size_t x, std::size_t y) { return s.node(x) < s.node(y); });
  for (std::size_t node : storedNodes) {
    if (!onLeft.count(node)) return {Breach::Kind::storedOff, node};
  }
  for (std::size_t node : nodes) {
    if (!onLeft.count(node)) return {Breach::Kind::nodeOff, node};
  }
  return {};
}

std::string show(const Breach& b) {
  return "kind " + std::to_string(static_cast<int>(b.kind)) + " at " + std::to_string(b.at) + " components " +
         std::to_string(b.components) + " largest " + std::to_string(b.largest);
}

bool same(const Breach& got, const Breach& expected, bool details) {
  if (got.kind != expected.kind) return false;
  if (got.kind == Breach::Kind::none || got.kind == Breach::Kind::empty || got.kind == Breach::Kind::ungrounded) return true;
  if (got.at != expected.at) return false;
  return !details || got.kind != Breach::Kind::apart || (got.components == expected.components && got.largest == expected.largest);
}

// A universe: a connected, grounded structure (its first `whole` bars: a polycube, or a sparse
// one with many bridges), more bars around it and some far off, out of its reach.
struct Universe {
  std::vector<Bar> bars;
  std::size_t whole = 0;
};
Universe randomUniverse(std::mt19937_64& rng, int round) {
  Universe u;
  u.bars = round % 2 == 0 ? trussmorph::planning::testing::randomDiagonalPolycube(rng, 1 + round % 10, 3).bars
                          : trussmorph::planning::testing::randomBarStructure(rng, 4 + round % 20, 3).bars;
  u.whole = u.bars.size();
  auto addNew = [&](Bar b) {
    if (std::find(u.bars.begin(), u.bars.end(), b) == u.bars.end()) u.bars.push_back(b);
  };
  for (const Bar& b : trussmorph::planning::testing::randomBarStructure(rng, 8, 5).bars) addNew(b);
  for (Bar b : trussmorph::planning::testing::randomBarStructure(rng, 3, 2).bars) {
    b.a.x += 10;
    b.b.x += 10;
    addNew(b);
  }
  return u;
}

}  // namespace

// check() after every change, against the recompute. The cases count how often the structure was
// sound before the one change check() then looked at alone, per kind of change and answer, so the
// test fails when that path is made to say "sound" (or "broken") where it is not.
TEST_CASE("check() answers as a full recompute does after random changes, also from the change alone", "[live]") {
  std::mt19937_64 rng(41);
  std::map<std::pair<int, bool>, std::size_t> alone;  // (change kind, sound after) -> cases
  std::size_t full = 0;
  for (int round = 0; round < 150; ++round) {
    const Universe universe = randomUniverse(rng, round);
    LiveStructure live(universe.bars);
    for (std::size_t id = 0; id < universe.whole; ++id) live.add(id);
    std::map<std::size_t, int> stored;
    bool soundBefore = false;
    int changesSince = 1;
    for (int step = 0; step < 80; ++step) {
      int kind = 0;
      const std::size_t bar = anyOf(rng, live.barCount());
      const std::size_t node = anyOf(rng, live.nodeCount());
      const auto roll = rng() % 10;
      if (roll < 2 && (live.touched(node) || rng() % 4 == 0)) {
        live.store(node, BarType::side);
        ++stored[node];
        kind = 2;
      } else if (roll == 2 && !live.storedNodes().empty()) {
        const std::size_t at = live.storedNodes()[anyOf(rng, live.storedNodes().size())];
        live.unstore(at, BarType::side);
        --stored[at];
        kind = 3;
      } else if (live.present(bar) && rng() % 3 != 0) {
        live.remove(bar);
        kind = 1;
      } else {
        if (live.present(bar)) continue;
        live.add(bar);
      }
      ++changesSince;
      if (rng() % 6 == 0) continue;  // sometimes two changes before the next question
      const Breach expected = recompute(live, {}, {}, stored, {});
      const Breach got = live.check();
      INFO("round " << round << " step " << step << ": got " << show(got) << ", expected " << show(expected));
      REQUIRE(same(got, expected, true));
      REQUIRE(same(live.breach(), expected, true));
      if (soundBefore && changesSince == 1) {
        ++alone[{kind, !expected}];
      } else {
        ++full;
      }
      soundBefore = !expected;
      changesSince = 0;
      // Back to a sound structure now and then, so the change-alone path gets asked often.
      if (expected && rng() % 2 == 0) {
        live = LiveStructure(universe.bars);
        for (std::size_t id = 0; id < universe.whole; ++id) live.add(id);
        stored.clear();
        changesSince = 1;
        soundBefore = false;
      }
    }
  }
  for (int kind = 0; kind < 4; ++kind) {
    INFO("change kind " << kind);
    CHECK(alone[{kind, true}] > 100);
    if (kind != 3) CHECK(alone[{kind, false}] > 30);  // taking a stored element away breaks nothing
  }
  CHECK(full > 500);
}

// without() against the recompute, and a removal series: moves (a few bars taken away, bars to
// touch, nodes to touch) asked one after the other with the kept ones before them, some kept after
// they were asked, some kept unasked, on structures sound or not, with stored elements.
TEST_CASE("without() and a removal series answer as a full recompute does", "[live]") {
  std::mt19937_64 rng(12);
  std::map<Breach::Kind, std::size_t> answers;
  std::size_t longest = 0;
  for (int round = 0; round < 300; ++round) {
    const Universe u = randomUniverse(rng, round);
    const std::vector<Bar>& universe = u.bars;
    LiveStructure live(universe);
    std::map<std::size_t, int> stored;
    const bool whole = round % 4 != 3;  // the whole first structure (sound), else bars at random
    for (std::size_t id = 0; id < universe.size(); ++id) {
      if (whole ? id < u.whole : rng() % 8 != 0 && (id < u.whole || rng() % 2 == 0)) live.add(id);
    }
    std::vector<std::size_t> present;
    for (std::size_t id = 0; id < universe.size(); ++id) {
      if (live.present(id)) present.push_back(id);
    }
    for (int k = 0; k < 6; ++k) {
      const std::size_t node = anyOf(rng, live.nodeCount());
      if (!live.touched(node)) continue;
      live.store(node, BarType::side);
      ++stored[node];
    }
    std::vector<std::size_t> ground;  // taking these away leaves the ground sooner
    for (std::size_t id = 0; id < universe.size(); ++id) {
      if (touchesGround(universe[id])) ground.push_back(id);
    }
    RemovalSeries series(live);
    std::vector<std::size_t> keptWithout;
    std::vector<std::size_t> keptTouching;
    std::vector<std::size_t> keptNodes;
    std::size_t keeps = 0;
    struct Move {
      std::vector<std::size_t> without;
      std::vector<std::size_t> touching;
      std::vector<std::size_t> nodes;
    };
    Move before;
    for (int ask = 0; ask < 32; ++ask) {
      std::vector<std::size_t> without;
      for (std::size_t k = anyOf(rng, 6) == 0 ? 2 : 1; k > 0; --k) {
        const bool onGround = round % 2 == 0 && !ground.empty() && rng() % 4 != 0;
        const std::size_t any = rng() % 8 == 0 ? anyOf(rng, live.barCount()) : present[anyOf(rng, present.size())];
        without.push_back(onGround ? ground[anyOf(rng, ground.size())] : any);
      }
      if (ask % 9 == 8) without.clear();
      std::vector<std::size_t> touching;
      std::vector<std::size_t> nodes;
      for (std::size_t k = anyOf(rng, 3); k > 0; --k) touching.push_back(anyOf(rng, live.barCount()));
      for (std::size_t k = anyOf(rng, 2); k > 0; --k) nodes.push_back(anyOf(rng, live.nodeCount()));
      const auto joined = [](std::vector<std::size_t> kept, const std::vector<std::size_t>& more) {
        kept.insert(kept.end(), more.begin(), more.end());
        return kept;
      };
      const std::vector<std::size_t> allWithout = joined(keptWithout, without);
      const std::vector<std::size_t> allTouching = joined(keptTouching, touching);
      const std::vector<std::size_t> allNodes = joined(keptNodes, nodes);
      // Kept: most moves that were found safe (as the executor keeps the moves it admits), and
      // some unasked or unsafe ones (as it keeps the first unstarted move).
      const bool asked = rng() % 5 != 0;
      bool safe = false;
      if (asked) {
        const Breach expected = recompute(live, std::set<std::size_t>(allWithout.begin(), allWithout.end()), allTouching,
                                          stored, allNodes);
        INFO("round " << round << " ask " << ask << ": expected " << show(expected));
        REQUIRE(same(live.without(allWithout, allTouching, allNodes), expected, true));
        REQUIRE(same(series.without(without, touching, nodes), expected, true));
        ++answers[expected.kind];
        safe = !expected;
      }
      const auto keep = [&](const Move& m) {
        series.keep(m.without, m.touching, m.nodes);
        keptWithout = joined(keptWithout, m.without);
        keptTouching = joined(keptTouching, m.touching);
        keptNodes = joined(keptNodes, m.nodes);
        REQUIRE(series.kept() == ++keeps);
      };
      const Move move{without, touching, nodes};
      if ((safe && rng() % 4 != 0) || rng() % 10 == 0) {
        // Sometimes the move before first: a series must not take what it found for the move
        // asked last as the answer for another one.
        if (rng() % 6 == 0) keep(before);
        keep(move);
      }
      before = move;
      longest = std::max(longest, keptWithout.size());
    }
  }
  for (Breach::Kind k : {Breach::Kind::none, Breach::Kind::apart, Breach::Kind::ungrounded, Breach::Kind::barOff, Breach::Kind::storedOff, Breach::Kind::nodeOff}) {
    INFO("kind " << static_cast<int>(k));
    CHECK(answers[k] > 20);
  }
  CHECK(longest > 15);
}

// withoutBar() with the bridges of TrussGraph and without (its own search from both ends), and
// withoutBarNear() within a few nodes (an answer when it settles, else none), for every present
// bar of sound structures.
TEST_CASE("withoutBar() with or without the bridges answers as a full recompute does on a sound structure", "[live]") {
  std::mt19937_64 rng(3);
  std::map<Breach::Kind, std::size_t> answers;
  std::map<bool, std::size_t> settled;  // withoutBarNear(bar, 6) answered, per whether the bar splits
  for (int round = 0; round < 200; ++round) {
    const std::vector<Bar> universe = trussmorph::planning::testing::randomBarStructure(rng, 1 + round % 12, 3).bars;
    LiveStructure live(universe);
    for (std::size_t id = 0; id < universe.size(); ++id) live.add(id);
    std::map<std::size_t, int> stored;
    for (int k = 0; k < 2; ++k) {
      const std::size_t node = anyOf(rng, live.nodeCount());
      live.store(node, BarType::side);
      ++stored[node];
    }
    const TrussGraph graph(universe);
    const std::vector<char> bridges = graph.bridges(live.presentMask());
    for (std::size_t bar = 0; bar < universe.size(); ++bar) {
      Breach expected = recompute(live, {bar}, {}, stored, {});
      if (expected.kind == Breach::Kind::apart) expected = Breach{Breach::Kind::apart, bar};
      const Breach got = live.withoutBar(bar, bridges);
      INFO("round " << round << " bar " << bar << ": got " << show(got) << ", expected " << show(expected));
      REQUIRE(same(got, expected, false));
      REQUIRE(same(live.withoutBar(bar), expected, false));
      if (const std::optional<Breach> near = live.withoutBarNear(bar, 6)) {
        REQUIRE(same(*near, expected, false));
        ++settled[bridges[bar] != 0];
      }
      REQUIRE(same(*live.withoutBarNear(bar, LiveStructure::unlimited), expected, false));
      ++answers[expected.kind];
    }
  }
  for (Breach::Kind k : {Breach::Kind::none, Breach::Kind::apart, Breach::Kind::empty, Breach::Kind::ungrounded, Breach::Kind::storedOff}) {
    INFO("kind " << static_cast<int>(k));
    CHECK(answers[k] > 5);
  }
  // Within 6 nodes the search settles for bars that close a short cycle and for bars that cut
  // off a few bars, and not for every bar.
  CHECK(settled[false] > 20);
  CHECK(settled[true] > 5);
  std::size_t asked = 0;
  for (const auto& [kind, count] : answers) asked += count;
  CHECK(settled[false] + settled[true] < asked);
}

TEST_CASE("presence is a property map and stored nodes come in coordinate order", "[live]") {
  const std::vector<Bar> bars = {*makeBar({2, 0, 0}, {2, 0, 1}), *makeBar({0, 0, 0}, {1, 0, 0}),
                                 *makeBar({1, 0, 0}, {2, 0, 0})};
  LiveStructure live(bars);
  live.add(0);
  live.add(2);
  CHECK(get(live.presence(), 0) == 1);
  CHECK(get(live.presence(), 1) == 0);
  live.store(*live.findNode({2, 0, 1}), BarType::side);
  live.store(*live.findNode({1, 0, 0}), BarType::side);
  REQUIRE(live.storedNodes().size() == 2);
  CHECK(live.node(live.storedNodes()[0]) == Node{1, 0, 0});
  CHECK(live.node(live.storedNodes()[1]) == Node{2, 0, 1});
  CHECK(!live.check());
  live.remove(0);  // (2,0,1) loses its only bar while it holds an element
  const Breach b = live.check();
  CHECK(b.kind == Breach::Kind::storedOff);
  CHECK(live.node(b.at) == Node{2, 0, 1});
}
