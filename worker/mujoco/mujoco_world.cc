#include "worker/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "worker/mujoco/mjcf_model.h"

namespace sda {
namespace {

// MuJoCo's default handlers print, append to MUJOCO_LOG.TXT in the working directory, and exit
// on an error. Here an error is the job's failure (simulation_failed), and warnings are read
// from mjData after each step (check_warnings).
[[noreturn]] void throw_error(const char* message) { throw std::runtime_error(std::string("MuJoCo: ") + message); }
void ignore_warning(const char*) {}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = ignore_warning;
  });
}

mjModel* load(const std::string& mjcf) {
  // 2.2 loads from files only: the document goes in as the one file of a virtual file system
  // (a 2 MB struct, so on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "job.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw std::runtime_error("MuJoCo: could not hold the model in memory");
  std::memcpy(vfs->filedata[vfs->nfile - 1], mjcf.data(), mjcf.size());
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo did not load the job's model: ") + error.data());
  return model;
}

}  // namespace

MujocoWorld::MujocoWorld(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
                         const GraspPlan* grasp, int active)
    : grasp_(grasp) {
  install_handlers();
  model_ = load(mjcf_model(scene, configuration, settings, grasp, active));
  data_ = mj_makeData(model_);
  if (!data_) {
    mj_deleteModel(model_);
    throw std::runtime_error("MuJoCo: could not allocate the job's data");
  }
  for (std::size_t i = 0; i < configuration.objects.size(); ++i) {
    const int body = mj_name2id(model_, mjOBJ_BODY, ("object" + std::to_string(i)).c_str());
    qpos_address_.push_back(model_->jnt_qposadr[model_->body_jntadr[body]]);
    if (configuration.objects[i] == active) {
      active_body_ = body;
      active_qpos_ = qpos_address_.back();
      active_dof_ = model_->jnt_dofadr[model_->body_jntadr[body]];
      planned_ = configuration.poses[i];
    }
  }
  if (grasp) {
    gripper_body_ = mj_name2id(model_, mjOBJ_BODY, "gripper");
    move_gripper();
  }
}

MujocoWorld::~MujocoWorld() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoWorld::move_gripper() {
  if (gripper_body_ < 0) return;
  const Eigen::Vector3d p = grasp_->path.position(data_->time);
  mjtNum* mocap = data_->mocap_pos + 3 * model_->body_mocapid[gripper_body_];
  for (int k = 0; k < 3; ++k) mocap[k] = p[k];
}

void MujocoWorld::step_to(double t) {
  // Fixed steps: stop at the one nearest t. The cap only guards against a time that does not
  // advance.
  const double dt = model_->opt.timestep;
  const auto cap = static_cast<std::int64_t>(std::ceil((t - data_->time) / dt)) + 2;
  for (std::int64_t n = 0; data_->time < t - dt / 2; ++n) {
    if (n > cap) throw std::runtime_error("MuJoCo did not reach t = " + std::to_string(t) + " s");
    mj_step(model_, data_);
    ++steps_;
    check_warnings();
    move_gripper();
    carry();
  }
}

// A diverged state (MuJoCo resets the data and carries on) or full contact buffers (it drops
// contacts) would be simulated wrongly from here on: the job fails instead.
void MujocoWorld::check_warnings() const {
  for (const int w : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS})
    if (data_->warning[w].number > 0)
      throw std::runtime_error(
          "MuJoCo: the simulation diverged (a bad number in the state at t = " + std::to_string(data_->time) + " s)");
  if (data_->warning[mjWARN_CONTACTFULL].number > 0 || data_->warning[mjWARN_CNSTRFULL].number > 0)
    throw std::runtime_error("MuJoCo: more contacts than its buffer holds (" + std::to_string(model_->nconmax) +
                             "): raise mujoco_contacts_per_body");
}

// While grasped, the object moves with the gripper, held where the grasp was planned: its
// planned orientation, its planned offset from the paddle, the paddle's velocity. Prescribed
// like this at every step, as Simbody prescribes it; a weld to the mocap paddle lagged it by
// 2τ·v (a mocap body has no velocity for the weld's damping: 8 mm at 1 m/s).
void MujocoWorld::carry() {
  if (!grasped_) return;
  const double t = data_->time;
  const Eigen::Vector3d p = planned_.position + grasp_->path.position(t) - grasp_->grasp_position;
  const Eigen::Vector3d v = grasp_->path.velocity(t);
  const Eigen::Quaterniond& q = planned_.orientation;
  mjtNum* qpos = data_->qpos + active_qpos_;
  mjtNum* qvel = data_->qvel + active_dof_;
  const std::array<double, 7> pose{p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  const std::array<double, 6> velocity{v.x(), v.y(), v.z(), 0, 0, 0};
  for (std::size_t k = 0; k < pose.size(); ++k) qpos[k] = pose[k];
  for (std::size_t k = 0; k < velocity.size(); ++k) qvel[k] = velocity[k];
}

void MujocoWorld::set_grasped(bool grasped) {
  if (gripper_body_ < 0) return;
  grasped_ = grasped;  // released, it keeps the path's velocity there (at rest: the path ends so)
  carry();
}

std::vector<Pose> MujocoWorld::object_poses() const {
  // From qpos, not xpos: after mj_step the kinematics are those of the step's start.
  std::vector<Pose> poses;
  poses.reserve(qpos_address_.size());
  for (int a : qpos_address_) {
    const mjtNum* q = data_->qpos + a;
    Pose p;
    p.position = {q[0], q[1], q[2]};
    p.orientation = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
    poses.push_back(p);
  }
  return poses;
}

Pose MujocoWorld::gripper_pose() const {
  if (gripper_body_ < 0) return {};
  const mjtNum* p = data_->mocap_pos + 3 * model_->body_mocapid[gripper_body_];
  Pose pose;
  pose.position = {p[0], p[1], p[2]};
  return pose;
}

// The contacts and their forces of the last step (2 ms old at most).
double MujocoWorld::gripper_contact_force(bool grasped) const {
  if (gripper_body_ < 0) return 0;
  const auto held = [&](int geom) {
    const int body = model_->geom_bodyid[geom];
    return body == gripper_body_ || (grasped && body == active_body_);
  };
  Eigen::Vector3d net = Eigen::Vector3d::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const bool held1 = held(c.geom1), held2 = held(c.geom2);
    if (held1 == held2) continue;  // neither, or the paddle on what it carries
    mjtNum local[6];
    mj_contactForce(model_, data_, i, local);
    // The contact frame's rows are its normal (from geom1 to geom2) and two tangents; the
    // force is geom1's on geom2.
    Eigen::Vector3d on_geom2 = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r)
      on_geom2 += local[r] * Eigen::Vector3d(c.frame[3 * r], c.frame[3 * r + 1], c.frame[3 * r + 2]);
    net += held2 ? on_geom2 : -on_geom2;
  }
  return net.norm();
}

}  // namespace sda
