// winta replay REPLAY.json [--set k=v]... --out DIR [--force]: the methods on real (or exported)
// sensor files, with simulated GNSS outages scored against the held-back RTK fixes.
#include <iostream>

#include "app/output_dir.h"
#include "app/replay.h"
#include "app/replay_description.h"
#include "cli/commands.h"

namespace winta::cli {

void add_replay_command(CLI::App& app, Action& action) {
  struct Args {
    std::string description, out;
    std::vector<std::string> sets;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("replay", "Run the methods on real sensor logs named in a replay description");
  cmd->add_option("description", a->description, "Replay description JSON file")->required();
  cmd->add_option("--set", a->sets, "Override a description value: path.to.key=value (repeatable)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->add_flag("--force", a->force, "Overwrite results in an existing output directory");
  cmd->callback([&action, a] {
    action = [a] {
      const app::ReplayDescription d = app::load_replay_description(a->description, parse_sets(a->sets));
      app::LoadedStreams in = app::load_streams(d);  // bad files fail before --out is created
      app::prepare_output_dir(a->out, a->force ? app::OutDirMode::Force : app::OutDirMode::Fresh);
      const app::ReplayResult r = app::execute_replay(d, std::move(in));
      app::write_replay_outputs(a->out, d, r);
      const app::SensorStreams& s = r.input.streams;
      std::cout << "replay " << d.name << ": " << s.imu.size() << " IMU samples, " << r.input.reference.all_gnss.size()
                << " GNSS epochs (" << s.gnss.size() << " used, " << r.input.reference.held_back.size()
                << " held back as reference), " << s.lio.size() << " LIO samples\n"
                << "initial heading " << s.heading_prior.yaw_rad * 57.29577951308232 << " deg: " << s.heading_note << "\n";
      app::print_replay_table(std::cout, r);
      std::cout << "results: " << a->out << "\n";
      bool any_failed = false;
      for (const auto& m : r.methods) any_failed = any_failed || (m.applicable && m.result.failed);
      return any_failed ? 1 : 0;
    };
  });
}

}  // namespace winta::cli
