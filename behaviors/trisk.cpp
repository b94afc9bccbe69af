// thesis chapter 4 — the Trisk instance; see trisk.hpp.
#include "behaviors/trisk.hpp"

namespace osm::behaviors {

Trisk::Trisk(Engine& e, hal::Robot r, vision::ColorModel c, vision::ShapeModel s,
             PerceptionConfig cfg)
    : engine(e),
      robot(r),
      config(cfg),
      colors(std::move(c)),
      shapes(std::move(s)),
      vision(r, colors, config),
      volumes(r.model),
      arm_joints(volumes.joint_indices(r.arm.chain().movable_names())),
      hand_joints(volumes.joint_indices(
          std::vector<std::string>{"finger_1", "finger_2", "finger_3", "spread_1"})) {}

void define(Trisk& trisk, BehaviorClass cls, Behavior (*function)(ProcessRef, Trisk*)) {
  cls.function = [t = &trisk, function](ProcessRef self) { return function(self, t); };
  trisk.engine.define(std::move(cls));
}

void Trisk::start() {
  define_body_schemas(*this);
  define_vision(*this);
  define_object_schemas(*this);
  define_looking(*this);
  arm_schema = engine.create_schema(SchemaType::Body, "arm", "BodyCoordination");
  engine.instantiate("ArmProjection", {arm_schema});
  camera_schema = engine.create_schema(SchemaType::Body, "camera", "CameraCoordination");
  engine.instantiate("Segmentation");
  engine.instantiate("LookAtTable", {}, config.look_at_table_priority);
  engine.instantiate("Hearing");
  engine.instantiate("Speaking");
}

std::shared_ptr<Trisk> start_trisk(Engine& engine, hal::Robot robot, const std::string& training,
                                   PerceptionConfig config) {
  auto t =
      std::make_shared<Trisk>(engine, robot, vision::ColorModel::load(training + "/colors.train"),
                              vision::ShapeModel::load(training + "/shapes.train"), config);
  t->start();
  return t;
}

}  // namespace osm::behaviors
