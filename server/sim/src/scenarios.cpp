#include <minder/server/sim/scenarios.hpp>

#include <random>
#include <stdexcept>

namespace minder::server::sim {
namespace {

WorldParams room() {
  WorldParams p;
  p.width_m = 7.0, p.depth_m = 8.0;
  p.furniture = {
      {5.6, 2.2, 6.6, 3.1, 0.75},    // the table with the objects
      {7.2, -3.4, 7.9, -1.8, 0.9},   // a cupboard in the far corner
      {2.8, -3.4, 3.6, -2.9, 0.45},  // a low shelf along the right wall
  };
  return p;
}

Person person(std::string name, bool master, double x, double y, double height, double speed) {
  Person p;
  p.name = std::move(name);
  p.master = master;
  p.x = x, p.y = y, p.height_m = height, p.speed_mps = speed;
  return p;
}

// The master faces the robot while it finds and recognises them, then walks away and never looks
// back (standing included); a stranger crosses between robot and master now and then.
std::vector<Person> walking_away(const std::string& name, std::mt19937& rng, WorldParams& params) {
  std::uniform_real_distribution<double> jitter(-0.25, 0.25), height(1.6, 1.85), pause(1.5, 3.0);
  Person m = person("master", true, 2.3 + jitter(rng), jitter(rng), height(rng), 0.4);
  m.paused_until = 2.5;
  m.faces_robot_until_s = m.paused_until;
  Person s = person("stranger", false, 0.0, 0.0, height(rng), 0.7);
  if (name == "behind") {
    // A loop through the room, four corners, pausing at two of them.
    m.path = {{5.0 + jitter(rng), 0.8 + jitter(rng), pause(rng)},
              {5.2 + jitter(rng), -1.7 + jitter(rng)},
              {2.4 + jitter(rng), -1.6 + jitter(rng), pause(rng)},
              {2.0 + jitter(rng), 0.8 + jitter(rng)}};
    m.loop = true;
    // Crosses the room on a lane through the loop, where robot and master are on either side of
    // it for part of each lap, waits by the wall, crosses back.
    s.x = 3.6 + jitter(rng), s.y = -3.1;
    s.enter_s = 8.0 + 4.0 * jitter(rng);
    s.path = {{s.x, 3.1, 10.0}, {s.x, -3.1, 10.0}};
  } else {
    // A corridor 2.4 m wide and 14 m long: the master walks its length with stops, weaving a
    // little, and stands at the far end; the stranger steps across it from a doorway.
    params.width_m = 2.4, params.depth_m = 14.0;
    params.furniture = {{13.2, -1.2, 14.0, -0.5, 0.9}};  // a cupboard at the far end
    m.y = 0.0;
    m.path = {{5.5 + jitter(rng), 0.35 + jitter(rng) / 2, pause(rng)},
              {8.5 + jitter(rng), -0.35 + jitter(rng) / 2, pause(rng)},
              {12.0 + jitter(rng), 0.2 + jitter(rng) / 2}};
    s.x = 6.5 + jitter(rng), s.y = -1.0;
    s.enter_s = 12.0 + 4.0 * jitter(rng);
    s.path = {{s.x, 1.0, 8.0}, {s.x, -1.0, 8.0}};
  }
  s.paused_until = s.enter_s;
  s.loop = true;
  return {m, s};
}

}  // namespace

World make_scenario(const std::string& name, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25), height(1.6, 1.85), pause(1.0, 2.5);
  const Pose robot{0.8, 0.0, 0.0};
  WorldParams params = room();
  std::vector<Person> people;
  if (name == "behind" || name == "corridor") {
    people = walking_away(name, rng, params);
  } else if (name == "follow") {
    Person m = person("master", true, 2.3 + jitter(rng), jitter(rng), height(rng), 0.45);
    m.path = {{3.6 + jitter(rng), 0.8 + jitter(rng), pause(rng)},
              {5.0 + jitter(rng), -0.6 + jitter(rng), pause(rng)},
              {4.2 + jitter(rng), -1.8 + jitter(rng), pause(rng)},
              {2.8 + jitter(rng), 0.4 + jitter(rng), pause(rng)}};
    m.paused_until = 1.5;  // stands still while the robot finds and recognises them
    m.loop = true;
    // A face-following robot cannot follow the back of a head: the master leads, looking back.
    m.watches_robot = true;
    Person s = person("stranger", false, 0.0, 3.2, height(rng), 0.8);
    s.enter_s = 6.0 + 2.0 * jitter(rng);
    s.paused_until = s.enter_s;
    s.x = 2.2 + jitter(rng);
    // Crosses the room, waits by the wall, crosses back: between robot and master each time.
    s.path = {{s.x, -3.2, 12.0}, {s.x, 3.2, 12.0}};
    s.loop = true;
    people = {m, s};
  } else if (name == "crowd") {
    // The master starts where a face can be found and recognised (1.5–2 m, as in `follow`): the
    // robot moves for nobody else, so a master out of detection range would never be found.
    Person m = person("master", true, 2.5 + jitter(rng), 0.5 + jitter(rng), height(rng), 0.3);
    m.path = {{3.2 + jitter(rng), -0.2 + jitter(rng), pause(rng)}, {2.5 + jitter(rng), 0.6 + jitter(rng), pause(rng)}};
    m.paused_until = 1.5;
    m.loop = true;
    m.watches_robot = true;
    people.push_back(m);
    const double spots[][2] = {{2.6, -1.2}, {3.6, 1.6}, {4.6, -0.4}, {2.2, 1.1}};
    for (int i = 0; i < 4; ++i) {
      Person o = person("guest " + std::to_string(i + 1), false, spots[i][0] + jitter(rng), spots[i][1] + jitter(rng),
                        height(rng), 0.3);
      if (i % 2 == 1) {
        o.path = {{o.x + 0.6, o.y - 0.5, pause(rng)}, {o.x, o.y, pause(rng)}};
        o.loop = true;
      }
      people.push_back(o);
    }
    // A passer-by crossing between the robot and the master, back and forth, as the stranger
    // does in `follow`: the master's face is hidden for a moment, another face is in front.
    Person c = person("guest 5", false, 1.9 + jitter(rng), -2.6, height(rng), 0.6);
    c.enter_s = 5.0 + 2.0 * jitter(rng);
    c.paused_until = c.enter_s;
    c.path = {{c.x, 2.6, 8.0}, {c.x, -2.6, 8.0}};
    c.loop = true;
    people.push_back(c);
  } else if (name == "household") {
    // The master walks as in `follow`; three strangers (nobody else is enrolled) walk about the
    // room on their own loops, each crossing between the robot and the master now and then.
    Person m = person("master", true, 2.3 + jitter(rng), jitter(rng), height(rng), 0.45);
    m.path = {{3.6 + jitter(rng), 0.8 + jitter(rng), pause(rng)},
              {5.0 + jitter(rng), -0.6 + jitter(rng), pause(rng)},
              {4.2 + jitter(rng), -1.8 + jitter(rng), pause(rng)},
              {2.8 + jitter(rng), 0.4 + jitter(rng), pause(rng)}};
    m.paused_until = 1.5;
    m.loop = true;
    m.watches_robot = true;
    people.push_back(m);
    const double lanes[] = {1.9, 3.0, 4.4};  // x of each stranger's crossing
    for (int i = 0; i < 3; ++i) {
      Person s = person("stranger " + std::to_string(i + 1), false, lanes[i] + jitter(rng), i % 2 ? 3.2 : -3.2,
                        height(rng), 0.5 + 0.1 * i);
      s.enter_s = 4.0 + 5.0 * i + 2.0 * jitter(rng);
      s.paused_until = s.enter_s;
      s.path = {{s.x, -s.y, pause(rng) + 4.0}, {s.x + 0.8, s.y * 0.5, pause(rng)}, {s.x, s.y, pause(rng) + 4.0}};
      s.loop = true;
      people.push_back(s);
    }
  } else if (name == "attention") {
    Person p = person("master", true, 4.6 + jitter(rng), 1.6 + jitter(rng), height(rng), 0.3);
    p.path = {{4.6, 1.9, pause(rng)}, {4.9, 1.5, pause(rng)}};  // steps along the table, turning
    p.loop = true;
    people.push_back(p);
  } else {
    throw std::invalid_argument("unknown sim scenario: " + name);
  }
  return World(std::move(params), robot, std::move(people));
}

}  // namespace minder::server::sim
