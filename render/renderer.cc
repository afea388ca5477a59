#define GL_GLEXT_PROTOTYPES 1
#include "render/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>


namespace cobuild::render {
namespace {

constexpr double kRobotHeight = 0.3;  // m, as in the engine's paths

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 model0;
layout(location = 3) in vec4 model1;
layout(location = 4) in vec4 model2;
layout(location = 5) in vec4 model3;
layout(location = 6) in vec4 color;
uniform mat4 view_projection;
out vec3 world_normal;
out vec4 base_color;
void main() {
  mat4 model = mat4(model0, model1, model2, model3);
  world_normal = normalize(mat3(model) * normal);
  base_color = color;
  gl_Position = view_projection * model * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
in vec4 base_color;
uniform vec3 light_direction;
out vec4 out_color;
void main() {
  vec3 n = normalize(world_normal);
  float diffuse = max(dot(n, -light_direction), 0.0);
  float fill = max(dot(n, normalize(vec3(0.6, 0.8, 0.4))), 0.0);
  vec3 lit = base_color.rgb * (0.35 + 0.55 * diffuse + 0.15 * fill);
  out_color = vec4(lit, base_color.a);
}
)";

// Triangles with per-vertex normals: x y z nx ny nz.
using Vertices = std::vector<float>;

void Triangle(Vertices& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  if (n.norm() < 1e-12f) return;
  n.normalize();
  for (const auto* p : {&a, &b, &c}) {
    out.insert(out.end(), {p->x(), p->y(), p->z(), n.x(), n.y(), n.z()});
  }
}

Vertices UnitBox() {  // [-0.5, 0.5]^3
  Vertices v;
  const float h = 0.5f;
  const Eigen::Vector3f c[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    Triangle(v, c[f[0]], c[f[1]], c[f[2]]);
    Triangle(v, c[f[0]], c[f[2]], c[f[3]]);
  }
  return v;
}

Vertices UnitCylinder(int segments = 24) {  // radius 1, z in [-0.5, 0.5]
  Vertices v;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * static_cast<float>(M_PI) * static_cast<float>(i + 1) / static_cast<float>(segments);
    const Eigen::Vector3f p0(std::cos(a0), std::sin(a0), -0.5f), p1(std::cos(a1), std::sin(a1), -0.5f);
    const Eigen::Vector3f q0(p0.x(), p0.y(), 0.5f), q1(p1.x(), p1.y(), 0.5f);
    // smooth sides
    const Eigen::Vector3f n0(p0.x(), p0.y(), 0), n1(p1.x(), p1.y(), 0);
    for (const auto& [p, n] : std::array<std::pair<Eigen::Vector3f, Eigen::Vector3f>, 6>{
             {{p0, n0}, {p1, n1}, {q1, n1}, {p0, n0}, {q1, n1}, {q0, n0}}}) {
      v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    }
    Triangle(v, {0, 0, 0.5f}, q0, q1);
    Triangle(v, {0, 0, -0.5f}, p1, p0);
  }
  return v;
}

Vertices MeshVertices(const models::TriangleMesh& mesh) {
  Vertices v;
  for (const auto& t : mesh.triangles) Triangle(v, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  return v;
}

Eigen::Matrix4f Perspective(double fov_deg, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fov_deg * M_PI / 180.0);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = static_cast<float>(f / aspect);
  m(1, 1) = static_cast<float>(f);
  m(2, 2) = static_cast<float>((far + near) / (near - far));
  m(2, 3) = static_cast<float>(2 * far * near / (near - far));
  m(3, 2) = -1.0f;
  return m;
}

Eigen::Matrix4f LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

GLuint Compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return shader;
}

// One shape on the GPU: its triangles, and a buffer of per-instance data.
struct Shape {
  GLuint vao{0}, vbo{0}, instances{0};
  GLsizei vertex_count{0};
};

// An instance: the model matrix (column-major) and an RGBA colour.
struct Instance {
  std::array<float, 16> model;
  std::array<float, 4> color;
};

Instance Make(const Eigen::Affine3f& model, const Eigen::Vector3f& rgb, float alpha) {
  Instance i;
  std::copy(model.matrix().data(), model.matrix().data() + 16, i.model.begin());
  i.color = {rgb.x(), rgb.y(), rgb.z(), alpha};
  return i;
}

}  // namespace

Eigen::Vector3f RobotColor(int i) {
  static const Eigen::Vector3f palette[] = {{0.90f, 0.33f, 0.20f}, {0.20f, 0.55f, 0.90f}, {0.30f, 0.75f, 0.30f},
                                            {0.95f, 0.75f, 0.15f}, {0.60f, 0.35f, 0.80f}, {0.15f, 0.75f, 0.75f},
                                            {0.85f, 0.45f, 0.65f}, {0.55f, 0.45f, 0.30f}};
  return palette[((i % 8) + 8) % 8];
}

Camera DefaultCamera(const models::World& world, double aspect) {
  Eigen::AlignedBox3d box;
  if (world.blueprint->size() == 0) {
    box.extend(Eigen::Vector3d(world.site.min.x(), world.site.min.y(), 0.0));
    box.extend(Eigen::Vector3d(world.site.max.x(), world.site.max.y(), 0.0));
  }
  for (models::PartIndex v = 0; v < world.blueprint->size(); ++v) {
    const double half = 0.5 * models::ShapeBounds(world.blueprint->type_of(v).shape).sizes().maxCoeff();
    box.extend(world.blueprint->part(v).position + Eigen::Vector3d::Constant(half));
    box.extend(world.blueprint->part(v).position - Eigen::Vector3d::Constant(half));
  }
  box.extend(Eigen::Vector3d(world.depot.x(), world.depot.y(), 0.0));
  Camera c;
  c.target = box.center();
  c.target.z() = 0.35 * box.max().z();
  // from above and aside, as close as keeps every corner of the box inside
  // 90% of the frame (the projection shrinks as the camera backs away)
  const Eigen::Vector3d direction = Eigen::Vector3d(-0.55, -0.95, 0.75).normalized();
  auto fits = [&](double distance) {
    const Eigen::Vector3d eye = c.target + distance * direction;
    const Eigen::Matrix4f vp = Perspective(c.fov_deg, aspect, 0.01, 1e4) * LookAt(eye, c.target);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
      const Eigen::Vector4f clip = vp * Eigen::Vector4f(static_cast<float>(corner.x()), static_cast<float>(corner.y()),
                                                        static_cast<float>(corner.z()), 1.0f);
      if (clip.w() <= 0.0f || std::abs(clip.x()) > 0.9f * clip.w() || std::abs(clip.y()) > 0.9f * clip.w()) {
        return false;
      }
    }
    return true;
  };
  double near = 0.0, far = 2.0 * std::max(box.sizes().norm(), 1.0);
  while (!fits(far)) far *= 2.0;
  for (int k = 0; k < 40; ++k) (fits(0.5 * (near + far)) ? far : near) = 0.5 * (near + far);
  c.eye = c.target + far * direction;
  return c;
}

struct Renderer::Impl {
  const models::World& world;
  FrameSettings settings;
  OffscreenContext context;
  GLuint program{0};
  std::vector<Shape> type_shapes;  // per part type
  Shape box, cylinder;
  int draw_calls{0};

  Impl(const models::World& w, const FrameSettings& s)
      : world(w), settings(s), context(s.width, s.height, s.target) {
    program = glCreateProgram();
    const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("shader link failed");
    box = Upload(UnitBox());
    cylinder = Upload(UnitCylinder());
    for (const auto& type : world.blueprint->types()) {
      if (std::holds_alternative<models::Box>(type.shape)) type_shapes.push_back(box);
      else if (std::holds_alternative<models::Cylinder>(type.shape)) type_shapes.push_back(cylinder);
      else type_shapes.push_back(Upload(MeshVertices(std::get<models::TriangleMesh>(type.shape))));
    }
  }

  static Shape Upload(const Vertices& v) {
    Shape s;
    glGenVertexArrays(1, &s.vao);
    glBindVertexArray(s.vao);
    glGenBuffers(1, &s.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glGenBuffers(1, &s.instances);
    glBindBuffer(GL_ARRAY_BUFFER, s.instances);
    for (int k = 0; k < 5; ++k) {
      glEnableVertexAttribArray(2 + k);
      glVertexAttribPointer(2 + k, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), reinterpret_cast<void*>(k * 4 * sizeof(float)));
      glVertexAttribDivisor(2 + k, 1);
    }
    s.vertex_count = static_cast<GLsizei>(v.size() / 6);
    return s;
  }

  void Draw(const Shape& s, const std::vector<Instance>& instances) {
    if (instances.empty()) return;
    glBindVertexArray(s.vao);
    glBindBuffer(GL_ARRAY_BUFFER, s.instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)), instances.data(),
                 GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLES, 0, s.vertex_count, static_cast<GLsizei>(instances.size()));
    ++draw_calls;
  }

  // the model matrix of a part type's unit shape at a pose
  Eigen::Affine3f PartModel(const models::PartType& type, const Eigen::Vector3d& at, const Eigen::Quaterniond& q) const {
    Eigen::Affine3f m = Eigen::Translation3f(at.cast<float>()) * q.cast<float>();
    if (const auto* b = std::get_if<models::Box>(&type.shape)) m = m * Eigen::Scaling(b->extents.cast<float>());
    else if (const auto* c = std::get_if<models::Cylinder>(&type.shape)) {
      m = m * Eigen::Scaling(static_cast<float>(c->radius), static_cast<float>(c->radius), static_cast<float>(c->length));
    }
    return m;
  }

  Image Render(const Snapshot& snap) {
    draw_calls = 0;
    context.MakeCurrent();
    const models::Blueprint& bp = *world.blueprint;
    glViewport(0, 0, settings.width, settings.height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program);
    Camera cam = settings.camera;
    if (cam.orbit_deg_per_s != 0.0) {
      const double a = cam.orbit_deg_per_s * snap.t * M_PI / 180.0;
      const Eigen::Vector3d d = cam.eye - cam.target;
      cam.eye = cam.target + Eigen::Vector3d(std::cos(a) * d.x() - std::sin(a) * d.y(),
                                             std::sin(a) * d.x() + std::cos(a) * d.y(), d.z());
    }
    const double dist = (cam.eye - cam.target).norm();
    const Eigen::Matrix4f vp = Perspective(cam.fov_deg, static_cast<double>(settings.width) / settings.height,
                                           0.02 * dist, 20.0 * dist) *
                               LookAt(cam.eye, cam.target);
    glUniformMatrix4fv(glGetUniformLocation(program, "view_projection"), 1, GL_FALSE, vp.data());
    const Eigen::Vector3f light = Eigen::Vector3f(0.35f, 0.5f, -0.8f).normalized();
    glUniform3fv(glGetUniformLocation(program, "light_direction"), 1, light.data());

    // the floor, the grid, the depot, the walls
    std::vector<Instance> boxes;
    const Eigen::Vector3d centre = cam.target;
    const double extent = 2.5 * std::max({world.site.max.x() - world.site.min.x(), world.site.max.y() - world.site.min.y(), 2.0});
    boxes.push_back(Make(Eigen::Translation3f(Eigen::Vector3f(static_cast<float>(centre.x()), static_cast<float>(centre.y()), -0.006f)) *
                             Eigen::Scaling(static_cast<float>(2 * extent), static_cast<float>(2 * extent), 0.01f),
                         {0.80f, 0.82f, 0.84f}, 1.0f));
    const double step = extent > 10 ? 1.0 : 0.5;
    for (double g = -extent; g <= extent + 1e-9; g += step) {
      const float gx = static_cast<float>(std::round((centre.x() + g) / step) * step);
      const float gy = static_cast<float>(std::round((centre.y() + g) / step) * step);
      boxes.push_back(Make(Eigen::Translation3f(gx, static_cast<float>(centre.y()), 0.0f) *
                               Eigen::Scaling(0.008f, static_cast<float>(2 * extent), 0.002f),
                           {0.66f, 0.68f, 0.71f}, 1.0f));
      boxes.push_back(Make(Eigen::Translation3f(static_cast<float>(centre.x()), gy, 0.0f) *
                               Eigen::Scaling(static_cast<float>(2 * extent), 0.008f, 0.002f),
                           {0.66f, 0.68f, 0.71f}, 1.0f));
    }
    boxes.push_back(Make(Eigen::Translation3f(static_cast<float>(world.depot.x()), static_cast<float>(world.depot.y()), 0.003f) *
                             Eigen::Scaling(0.8f, 0.8f, 0.006f),
                         {0.35f, 0.35f, 0.38f}, 1.0f));
    for (const auto& wall : world.walls) {
      boxes.push_back(Make(Eigen::Translation3f(wall.position.cast<float>()) * wall.rotation.cast<float>() *
                               Eigen::Scaling(wall.extents.cast<float>()),
                           {0.62f, 0.60f, 0.56f}, 1.0f));
    }
    // placed parts, by shape; ghosts after the opaque pass
    std::vector<std::vector<Instance>> solid(type_shapes.size()), ghost(type_shapes.size());
    std::vector<const Snapshot::PartPose*> pose_of(snap.moved.empty() ? 0 : bp.size(), nullptr);
    for (const Snapshot::PartPose& pose : snap.moved) {
      if (pose.part >= 0 && pose.part < bp.size()) pose_of[pose.part] = &pose;
    }
    for (models::PartIndex v = 0; v < bp.size(); ++v) {
      const models::Part& part = bp.part(v);
      const models::PartType& type = bp.type_of(v);
      const Snapshot::PartPose* moved = pose_of.empty() ? nullptr : pose_of[v];
      const Eigen::Affine3f model = moved ? PartModel(type, moved->position, moved->rotation)
                                          : PartModel(type, part.position, part.rotation);
      const int by = v < static_cast<models::PartIndex>(snap.placed_by.size()) ? snap.placed_by[v] : -1;
      const char mark = v < static_cast<models::PartIndex>(snap.highlight.size()) ? snap.highlight[v] : 0;
      if (by >= 0 && mark == 1) solid[part.type].push_back(Make(model, {0.88f, 0.18f, 0.14f}, 1.0f));
      else if (by >= 0 && mark == 2) solid[part.type].push_back(Make(model, {1.0f, 0.72f, 0.08f}, 1.0f));
      else if (by >= 0) solid[part.type].push_back(Make(model, RobotColor(by), 1.0f));
      else if (settings.ghosts) ghost[part.type].push_back(Make(model, {0.55f, 0.58f, 0.62f}, 0.16f));
    }
    // robots: a cylinder body and a cap; a delivery robot carries its part on top
    std::vector<Instance> robots;
    for (const RobotPose& r : snap.robots) {
      const float rad = static_cast<float>(world.robots.radius);
      const Eigen::Vector3f body_color = r.delivery ? Eigen::Vector3f(0.25f, 0.27f, 0.30f) : RobotColor(r.team_index);
      robots.push_back(Make(Eigen::Translation3f(static_cast<float>(r.position.x()), static_cast<float>(r.position.y()),
                                                 static_cast<float>(0.5 * kRobotHeight)) *
                                Eigen::Scaling(rad, rad, static_cast<float>(kRobotHeight)),
                            body_color, 1.0f));
      if (r.carrying >= 0) {
        const models::PartType& type = bp.type_of(r.carrying);
        const double half = 0.5 * models::ShapeBounds(type.shape).sizes().z();
        const Eigen::Vector3d at(r.position.x(), r.position.y(), kRobotHeight + half + 0.01);
        solid[bp.part(r.carrying).type].push_back(
            Make(PartModel(type, at, bp.part(r.carrying).rotation), {0.92f, 0.92f, 0.90f}, 1.0f));
      }
    }
    // opaque geometry nearest first and the floor last, so the depth test rejects hidden
    // fragments before they are shaded (the picture is the same in any order)
    const Eigen::Vector3f eye = cam.eye.cast<float>();
    auto nearest_first = [&eye](std::vector<Instance>& list) {
      auto depth = [&eye](const Instance& i) {
        return (Eigen::Vector3f(i.model[12], i.model[13], i.model[14]) - eye).squaredNorm();
      };
      std::sort(list.begin(), list.end(), [&depth](const Instance& a, const Instance& b) { return depth(a) < depth(b); });
    };
    for (std::size_t t = 0; t < type_shapes.size(); ++t) {
      nearest_first(solid[t]);
      Draw(type_shapes[t], solid[t]);
    }
    Draw(cylinder, robots);
    Draw(box, boxes);
    glEnable(GL_BLEND);
    // colour blends over what is behind; alpha stays 1 (the frame is an opaque picture,
    // not a layer: a ghost must not make the PNG see-through)
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (std::size_t t = 0; t < type_shapes.size(); ++t) Draw(type_shapes[t], ghost[t]);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    Image image = context.ReadPixels();
    if (settings.overlay) {
      int placed = 0;
      for (int by : snap.placed_by) placed += by >= 0;
      char text[96];
      std::snprintf(text, sizeof text, "t = %.1f s   placed %d / %d", snap.t, placed, bp.size());
      const int scale = std::max(1, settings.height / 240);
      DrawText(image, 8 * scale, 6 * scale, snap.caption.empty() ? text : snap.caption, scale, {0.1f, 0.1f, 0.12f});
    }
    return image;
  }
};

Renderer::Renderer(const models::World& world, const FrameSettings& settings)
    : impl_(std::make_unique<Impl>(world, settings)) {}
Renderer::~Renderer() = default;
Image Renderer::Render(const Snapshot& snapshot) { return impl_->Render(snapshot); }
void Renderer::SetCamera(const Camera& camera) { impl_->settings.camera = camera; }
int Renderer::last_draw_calls() const { return impl_->draw_calls; }
std::string Renderer::Description() const { return impl_->context.Description(); }

// ---- a 5x7 pixel font for the overlay ----

void DrawText(Image& image, int x, int y, const std::string& text, int scale, const Eigen::Vector3f& color) {
  // each glyph: 7 rows of 5 bits, most significant bit left
  static const std::map<char, std::array<std::uint8_t, 7>> font = {
      {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},    {'2', {14, 17, 1, 2, 4, 8, 31}},
      {'3', {31, 2, 4, 2, 1, 17, 14}},     {'4', {2, 6, 10, 18, 31, 2, 2}},   {'5', {31, 16, 30, 1, 1, 17, 14}},
      {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},     {'8', {14, 17, 17, 14, 17, 17, 14}},
      {'9', {14, 17, 17, 15, 1, 2, 12}},   {'.', {0, 0, 0, 0, 0, 12, 12}},    {'/', {1, 1, 2, 4, 8, 16, 16}},
      {'=', {0, 0, 31, 0, 31, 0, 0}},      {':', {0, 12, 12, 0, 12, 12, 0}},  {'-', {0, 0, 0, 31, 0, 0, 0}},
      {'a', {0, 0, 14, 1, 15, 17, 15}},    {'c', {0, 0, 14, 16, 16, 17, 14}}, {'d', {1, 1, 13, 19, 17, 17, 15}},
      {'e', {0, 0, 14, 17, 31, 16, 14}},   {'l', {12, 4, 4, 4, 4, 4, 14}},    {'p', {0, 0, 30, 17, 30, 16, 16}},
      {'s', {0, 0, 15, 16, 14, 1, 30}},    {'t', {8, 8, 28, 8, 8, 9, 6}},     {'r', {0, 0, 22, 25, 16, 16, 16}},
      {'o', {0, 0, 14, 17, 17, 17, 14}},   {'b', {16, 16, 22, 25, 17, 17, 30}}};
  const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(255 * color.x()), static_cast<std::uint8_t>(255 * color.y()),
                               static_cast<std::uint8_t>(255 * color.z())};
  int pen = x;
  for (char ch : text) {
    auto it = font.find(ch);
    if (it != font.end()) {
      for (int row = 0; row < 7; ++row) {
        for (int col = 0; col < 5; ++col) {
          if (!(it->second[row] & (16 >> col))) continue;
          for (int dy = 0; dy < scale; ++dy) {
            for (int dx = 0; dx < scale; ++dx) {
              const int px = pen + col * scale + dx, py = y + row * scale + dy;
              if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
              std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(py) * image.width + px) * 4;
              p[0] = rgb[0];
              p[1] = rgb[1];
              p[2] = rgb[2];
              p[3] = 255;
            }
          }
        }
      }
    }
    pen += 6 * scale;
  }
}

}  // namespace cobuild::render
