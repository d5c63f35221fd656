#include "test/bench/recorded_frames.h"

#include "test/bench/bench_scenes.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"

namespace povbench {

RecordedFrames RecordFrames(const std::vector<std::string>& envs, int per_env,
                            int width, int height) {
  RecordedFrames out;
  for (const std::string& env : envs) {
    BenchScene scene = LoadBenchScene(env, per_env);
    CameraSpec spec = scene.scenario.camera;
    if (width > 0 && height > 0) {
      spec.width = width;
      spec.height = height;
    }
    out.camera = CameraModel(spec);
    out.robot = scene.scenario.robot;
    CameraRenderer renderer(spec);
    for (size_t i = 0; i < scene.worlds.size(); ++i) {
      CameraFrame frame;
      renderer.Render(*scene.worlds[i], *scene.terrain, &frame);
      RecordedFrame rec;
      rec.labels = frame.labels.clone();
      rec.depth = frame.depth.clone();
      rec.mask = NavigabilityMask(rec.labels, scene.scenario.navigable);
      const Pose2 pose = scene.worlds[i]->robot_pose();
      rec.goal_body = pose.Inverse(scene.goals[i]);
      out.frames.push_back(std::move(rec));
    }
  }
  return out;
}

Observation ObservationOf(const RecordedFrames& recorded, size_t i) {
  const RecordedFrame& f = recorded.frames[i % recorded.frames.size()];
  Observation o;
  o.time = 1.0;
  o.dt = 0.1;
  o.labels = f.labels;
  o.mask = f.mask;
  o.depth = f.depth;
  o.camera = &recorded.camera;
  o.goal_body = f.goal_body;
  o.v = 0.5;
  o.omega = 0.0;
  o.robot = recorded.robot;
  return o;
}

}  // namespace povbench
