// `minder-eval sim-views`: the simulated robot's camera views of every face it can wear, standing
// at several distances in front of it, written as PNGs with a ground-truth CSV in the detection
// evaluation's format — so `minder-eval detection --images DIR --gt DIR/gt.csv --method all`
// measures which detector finds the simulated faces, per distance (`split` = the distance).
#include <minder/eval/command.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include <minder/server/sim/sim_frame_source.hpp>

namespace {

using minder::eval::UsageError;
namespace sim = minder::server::sim;

nlohmann::json run(const minder::eval::Args& args) {
  const std::filesystem::path out = args.str("out");
  std::filesystem::create_directories(out);
  const auto faces = sim::load_face_crops(args.str_or("faces", sim::kDefaultFaceDir));
  sim::CameraModel cam;
  std::ofstream gt(out / "gt.csv");
  if (!gt) throw UsageError("--out: cannot write " + (out / "gt.csv").string());
  gt << "split,image,x,y,w,h\n";
  int written = 0;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (const double d : {0.6, 0.9, 1.2, 1.6, 2.2}) {
      const auto v = sim::standing_view(faces[i], 1.75, d, i % 2 ? 0.2 : -0.2, cam);
      std::ostringstream name, split;
      name << "face" << i << "_" << static_cast<int>(d * 100) << "cm.png";
      split << static_cast<int>(d * 100) << "cm";
      cv::imwrite((out / name.str()).string(), v.image);
      gt << split.str() << "," << name.str() << "," << v.face.x << "," << v.face.y << "," << v.face.width << ","
         << v.face.height << "\n";
      ++written;
    }
  return {{"faces", faces.size()},
          {"detectable_faces", sim::detectable_faces(faces, cam).size()},
          {"images", written},
          {"out", out.string()}};
}

const minder::eval::Registration kSimViews{
    {"sim-views", "--out DIR [--faces DIR]", {"out", "faces"}, {}, run}};

}  // namespace
