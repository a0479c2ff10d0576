#include "sim/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/mujoco_errors.h"

namespace softbench::sim {

struct OffscreenRenderer::GlContext {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's own colour buffer (RGBA)
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height)
    : model_(model), width_(width), height_(height), gl_(std::make_unique<GlContext>()) {
  if (model->vis.global.offwidth < width || model->vis.global.offheight < height) {
    throw SimulationError("renderer: offscreen buffer " + std::to_string(model->vis.global.offwidth) +
                          "x" + std::to_string(model->vis.global.offheight) + " is smaller than " +
                          std::to_string(width) + "x" + std::to_string(height));
  }
  // An OSMesa context sized to MuJoCo's offscreen buffer; MuJoCo renders into its own FBO.
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw SimulationError("renderer: OSMesaCreateContextExt failed");
  const int ow = model->vis.global.offwidth, oh = model->vis.global.offheight;
  gl_->buffer.resize(static_cast<size_t>(ow) * oh * 4);
  if (!OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, ow, oh)) {
    OSMesaDestroyContext(gl_->context);
    throw SimulationError("renderer: OSMesaMakeCurrent failed");
  }
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultCamera(&camera_);
  mjv_makeScene(model, &scene_, 4000);
  mjr_makeContext(model, &context_, mjFONTSCALE_50);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    throw SimulationError("renderer: offscreen framebuffer not available");
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  if (gl_->context) OSMesaDestroyContext(gl_->context);
}

void OffscreenRenderer::UpdateScene(mjData* data, int camera_id, const mjvOption& option) {
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model_, data, &option, nullptr, &camera_, mjCAT_ALL, &scene_);
}

cv::Mat OffscreenRenderer::Draw(bool segment, const GeomFilter& hide, cv::Mat* depth_m) {
  // Hidden geoms move behind the drawn ones and ngeom stops before them; segment ids stay those of
  // the full scene, so labels mean the same in every pass.
  const int ngeom = scene_.ngeom;
  if (hide) {
    saved_geoms_.assign(scene_.geoms, scene_.geoms + ngeom);
    const auto kept = std::stable_partition(scene_.geoms, scene_.geoms + ngeom,
                                            [&](const mjvGeom& g) { return !hide(g); });
    scene_.ngeom = static_cast<int>(kept - scene_.geoms);
  }
  scene_.flags[mjRND_SEGMENT] = segment;
  scene_.flags[mjRND_IDCOLOR] = segment;
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (hide) {
    std::copy(saved_geoms_.begin(), saved_geoms_.end(), scene_.geoms);
    scene_.ngeom = ngeom;
  }
  cv::Mat rgb(height_, width_, CV_8UC3);
  cv::Mat depth;
  if (depth_m) depth.create(height_, width_, CV_32F);
  mjr_readPixels(rgb.data, depth_m ? depth.ptr<float>() : nullptr, viewport, &context_);
  if (depth_m) {
    // The depth buffer holds OpenGL's window depth in [0, 1]; MuJoCo's clip planes make it metric.
    const double extent = model_->stat.extent;
    const double znear = model_->vis.map.znear * extent, zfar = model_->vis.map.zfar * extent;
    for (int y = 0; y < depth.rows; ++y) {
      float* row = depth.ptr<float>(y);
      for (int x = 0; x < depth.cols; ++x) row[x] = static_cast<float>(znear * zfar / (zfar - row[x] * (zfar - znear)));
    }
    cv::flip(depth, *depth_m, 0);
  }
  // OpenGL rows run bottom-up and MuJoCo gives RGB: flip and reorder for OpenCV.
  cv::Mat bgr;
  cv::flip(rgb, rgb, 0);
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat OffscreenRenderer::DecodeSegmentIds(const cv::Mat& segment_bgr) {
  cv::Mat ids(segment_bgr.size(), CV_32S);
  for (int y = 0; y < segment_bgr.rows; ++y) {
    const cv::Vec3b* src = segment_bgr.ptr<cv::Vec3b>(y);
    int* dst = ids.ptr<int>(y);
    for (int x = 0; x < segment_bgr.cols; ++x) {
      // mjRND_IDCOLOR writes segid+1 as r + 256 g + 65536 b.
      dst[x] = src[x][2] + 256 * src[x][1] + 65536 * src[x][0];
    }
  }
  return ids;
}

void RequireDepthComparableScene(const mjModel* m, int hand_geom_group, const std::string& context) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] != hand_geom_group) continue;
    const int mat = m->geom_matid[g];
    const float alpha = mat >= 0 ? m->mat_rgba[4 * mat + 3] : m->geom_rgba[4 * g + 3];
    if (alpha < 0.995f) {
      throw SimulationError(context + ": hand geom " + std::to_string(g) +
                            " is transparent; the visible mask needs opaque hand geoms");
    }
  }
  for (int t = 0; t < m->ntex; ++t) {
    if (m->tex_type[t] == mjTEXTURE_SKYBOX) {
      throw SimulationError(context + ": a skybox texture breaks the visible mask");
    }
  }
  for (int k = 0; k < m->nmat; ++k) {
    if (m->mat_reflectance[k] > 0) throw SimulationError(context + ": a reflective material breaks the visible mask");
  }
}

}  // namespace softbench::sim
