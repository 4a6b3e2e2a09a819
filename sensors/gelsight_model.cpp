#include "sensors/gelsight_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "sensors/image_noise.h"
#include "sensors/tactile_force_calibration.h"
#include "sensors/vector_clones.h"
#include "sensors/winkler_gel.h"

namespace twin {
namespace {

double msSince(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

// img = background x marker factor x LED intensity, per pixel and channel: the untouched gel.
TWIN_VECTOR_CLONES
void litBackground(const float* __restrict bg, const float* __restrict marker_factor, const float* __restrict led,
                   float* __restrict img, int pixels) {
  const float l0 = led[0], l1 = led[1], l2 = led[2];
  for (int i = 0; i < pixels; ++i) {
    const float m = marker_factor[i];
    img[3 * i] = bg[3 * i] * m * l0;
    img[3 * i + 1] = bg[3 * i + 1] * m * l1;
    img[3 * i + 2] = bg[3 * i + 2] * m * l2;
  }
}

// The same products as litBackground followed by the shading's multiply, in the same order, in one
// pass: img = background x marker factor x LED intensity x shading ratio.
TWIN_VECTOR_CLONES
void litShaded(const float* __restrict bg, const float* __restrict marker_factor, const float* __restrict led,
               const float* __restrict shade, float* __restrict img, int pixels) {
  const float l0 = led[0], l1 = led[1], l2 = led[2];
  for (int i = 0; i < pixels; ++i) {
    const float m = marker_factor[i];
    img[3 * i] = bg[3 * i] * m * l0 * shade[3 * i];
    img[3 * i + 1] = bg[3 * i + 1] * m * l1 * shade[3 * i + 1];
    img[3 * i + 2] = bg[3 * i + 2] * m * l2 * shade[3 * i + 2];
  }
}

// One row of the gel's slopes where it follows the surface (pressed, 0 < depth < cap) and 0 elsewhere:
// the thin layer's whole rule, as selects the vectoriser takes.
TWIN_VECTOR_CLONES
void pressedSlopesRow(const float* __restrict depth, const float* __restrict sx, const float* __restrict sy, float cap,
                      int n, float* __restrict gx, float* __restrict gy) {
  for (int i = 0; i < n; ++i) {
    const bool follows = (depth[i] > 0.f) & (depth[i] < cap);
    gx[i] = follows ? sx[i] : 0.f;
    gy[i] = follows ? sy[i] : 0.f;
  }
}

TactilePipelineParams resolvedPipeline(const GelSightParams& p) {
  TactilePipelineParams q = p.pipeline;
  // k not given: E / t is the thin layer's exact constant; an elastic gel is calibrated on presses.
  if (q.normal_force_k_N_per_mm3 <= 0)
    q.normal_force_k_N_per_mm3 = p.gel.contact_model == GelContactModel::kThinLayer ? defaultNormalForceK(p.gel)
                                                                                      : fitElasticNormalForceK(p);
  q.depth_offset_mm = p.degradation.recalibration_depth_offset_mm;
  return q;
}

}  // namespace

GelSightModel::GelSightModel(const GelSightParams& params, const Rng& rng, int finger)
    : params_(params),
      rng_(rng),
      finger_(finger),
      bg_(makeTactileBackground(params.grid, params.optics)),
      lights_(tactileLightDirections(params.optics)),
      shader_(params.optics, lights_),
      marker_rest_px_(markerRestPositionsPx(params.grid, params.optics)),
      features_(params.grid, params.optics, bg_, resolvedPipeline(params)) {
  const TactileGrid& g = params.grid;
  TWIN_DEMAND(g.width_px >= 8 && g.height_px >= 8 && g.mm_per_px > 0, "tactile grid too small");
  TWIN_DEMAND(params.gel.spread_sigma_mm / g.mm_per_px <= kMaxBlurSigmaPx, "gel spreading wider than the blur takes");
  TWIN_DEMAND(params.gel.thickness_mm > 0 && params.gel.thickness_mm < params.optics.light_distance_mm,
              "gel thickness must be positive and below the LED distance");
  TWIN_DEMAND(params.gel.shear_decay_mm > 0, "shear decay length must be positive");
  TWIN_DEMAND(params.gel.poisson_ratio >= 0 && params.gel.poisson_ratio < 0.5, "gel Poisson ratio must be in [0, 0.5)");
  if (params.gel.contact_model != GelContactModel::kThinLayer) {
    ElasticGelParams solid;
    solid.youngs_modulus_MPa = params.gel.youngs_modulus_MPa;
    solid.poisson_ratio = params.gel.poisson_ratio;
    if (params.gel.contact_model == GelContactModel::kElasticLayer) solid.thickness_mm = params.gel.thickness_mm;
    elastic_.emplace(g, solid, params.gel.thickness_mm, params.gel.contact_cell_px);
  }
  setDegradation(params.degradation);
  initMarkerFactor();
  // The pipeline's reference frame: the untouched pad, averaged over many frames (noise-free).
  TactileMsg ref;
  ref.rgb.resize(static_cast<std::size_t>(g.pixels()) * 3);
  TactileContactInput none;
  rasterizeIndentation(g, none, params.gel.thickness_mm, truth_.depth_mm, shear_x_, shear_y_, truth_.contact_box);
  truth_.gel_depth_mm.assign(g.pixels(), 0.f);
  truth_.marker_px = marker_rest_px_;
  renderImage(ref.rgb, false);
  features_.setReferenceFrame(ref.rgb);
}

void GelSightModel::setDegradation(const TactileDegradation& d) {
  TWIN_DEMAND((d.led_intensity.array() >= 0).all(), "LED intensity must be >= 0");
  TWIN_DEMAND(d.gel_sensitivity >= 0 && d.worn_patch_sensitivity >= 0, "gel sensitivity must be >= 0");
  TWIN_DEMAND(d.dead_pixel_fraction >= 0 && d.dead_pixel_fraction <= 1, "dead pixel fraction must be in [0, 1]");
  TWIN_DEMAND(d.blur_sigma_px >= 0 && d.worn_patches >= 0, "blur and patch count must be >= 0");
  params_.degradation = d;
  lit_image_valid_ = false;  // the LEDs may have changed
  features_.params().depth_offset_mm = d.recalibration_depth_offset_mm;
  const TactileGrid& g = params_.grid;
  const int N = g.pixels();
  // Patches and dead pixels come from fixed sub-streams: the same seed wears the same pad.
  Rng wear = rng_.substream("gel_wear");
  sensitivity_.clear();
  if (d.gel_sensitivity != 1.0 || d.worn_patches > 0) {
    sensitivity_.assign(N, static_cast<float>(d.gel_sensitivity));
    for (int k = 0; k < d.worn_patches; ++k) {
      const double cx = wear.uniform(-0.5, 0.5) * g.widthMm(), cy = wear.uniform(-0.5, 0.5) * g.heightMm();
      for (int v = 0; v < g.height_px; ++v)
        for (int u = 0; u < g.width_px; ++u) {
          const double r = std::hypot(g.xMm(u) - cx, g.yMm(v) - cy);
          // Linear rim of 0.2 mm: wear fades out rather than stopping at a sharp edge.
          const double inside = std::clamp((d.worn_patch_radius_mm - r) / 0.2 + 0.5, 0.0, 1.0);
          const double f = 1.0 - inside * (1.0 - d.worn_patch_sensitivity);
          sensitivity_[v * g.width_px + u] = std::min(sensitivity_[v * g.width_px + u], static_cast<float>(d.gel_sensitivity * f));
        }
    }
  }
  dead_pixels_.clear();
  const int n_dead = static_cast<int>(std::llround(d.dead_pixel_fraction * N));
  if (n_dead > 0) {
    Rng dead = rng_.substream("dead_pixels");
    std::vector<int> idx(N);
    for (int i = 0; i < N; ++i) idx[i] = i;
    for (int i = 0; i < n_dead; ++i) {  // partial Fisher-Yates: distinct pixels
      const int j = i + static_cast<int>(dead.next() % static_cast<std::uint64_t>(N - i));
      std::swap(idx[i], idx[j]);
    }
    dead_pixels_.assign(idx.begin(), idx.begin() + n_dead);
  }
}

void GelSightModel::spreadSlopes(const TactileContactInput& contact, double sigma_px) {
  const TactileGrid& g = params_.grid;
  const int W = g.width_px, H = g.height_px;
  for (std::vector<float>* plane : {&gel_slopes_.x, &gel_slopes_.y}) {
    if (static_cast<int>(plane->size()) != W * H) plane->assign(W * H, 0.f);
    for (int v = slope_box_.v0; v <= slope_box_.v1; ++v)
      std::fill(plane->begin() + v * W + slope_box_.u0, plane->begin() + v * W + slope_box_.u1 + 1, 0.f);
  }
  slope_box_ = PixelBox{};
  smooth_slopes_ = !contact.normals_G.empty();
  // The thin layer is deformed where it is pressed only; an elastic gel also around it.
  const PixelBox& cb = truth_.contact_box;
  const PixelBox& region = elastic_ ? elastic_->surfaceBox() : cb;
  if (!smooth_slopes_ || cb.empty()) return;
  // The gel follows the surface where it is pressed and not bottomed out; elsewhere it is flat (thin
  // layer) or, around an elastic gel's contact, its sunk surface, whose slopes the depth map's
  // differences give (it is smooth there: the object's seams are only where it touches). Spread as
  // the depth is (the blur is linear, so these are the spread depth's slopes but for the seams).
  const float cap = static_cast<float>(params_.gel.thickness_mm);
  const float inv2s = static_cast<float>(0.5 / g.mm_per_px);
  const int n = region.u1 - region.u0 + 1;
  if (!elastic_) {
    for (int v = region.v0; v <= region.v1; ++v) {
      const int i = v * W + region.u0;
      pressedSlopesRow(&truth_.depth_mm[i], &slopes_.x[i], &slopes_.y[i], cap, n, &gel_slopes_.x[i], &gel_slopes_.y[i]);
    }
  } else {
    const std::vector<float>& h = elastic_->surfaceMm();
    for (int v = region.v0; v <= region.v1; ++v)
      for (int u = region.u0; u <= region.u1; ++u) {
        const int i = v * W + u;
        const float d = truth_.depth_mm[i];
        if (d > 0.f && d < cap) {
          gel_slopes_.x[i] = slopes_.x[i];
          gel_slopes_.y[i] = slopes_.y[i];
        } else if (d == 0.f) {  // x grows with u, y with -v (the shader's differences)
          gel_slopes_.x[i] = (h[v * W + std::min(u + 1, W - 1)] - h[v * W + std::max(u - 1, 0)]) * inv2s;
          gel_slopes_.y[i] = (h[std::max(v - 1, 0) * W + u] - h[std::min(v + 1, H - 1) * W + u]) * inv2s;
        } else {
          gel_slopes_.x[i] = gel_slopes_.y[i] = 0.f;
        }
      }
  }
  slope_box_ = gaussianBlur(gel_slopes_.x, W, H, sigma_px, region, scratch_);
  gaussianBlur(gel_slopes_.y, W, H, sigma_px, region, scratch_);
}

void GelSightModel::renderImage(std::vector<std::uint8_t>& rgb, bool with_noise) {
  const TactileGrid& g = params_.grid;
  const TactileOptics& o = params_.optics;
  const TactileDegradation& dg = params_.degradation;
  const int W = g.width_px, H = g.height_px, N = W * H;
  auto clock = std::chrono::steady_clock::now();
  updateMarkerFactor();
  stage_ms_.markers += msSince(clock);

  // Shading ratios only where the gel is deformed (and one pixel around, for the gradient's reach);
  // 1 elsewhere. Stored for the box only.
  const PixelBox sb = gel_box_.grown(1, W, H);
  const int sbw = sb.empty() ? 0 : sb.u1 - sb.u0 + 1;
  shader_.shadeBox(truth_.gel_depth_mm, W, H, g.mm_per_px, sb, sensitivity_.empty() ? nullptr : sensitivity_.data(),
                   shade_, smooth_slopes_ ? &gel_slopes_ : nullptr);
  stage_ms_.shading = msSince(clock);
  const float led[3] = {static_cast<float>(dg.led_intensity[0]), static_cast<float>(dg.led_intensity[1]),
                        static_cast<float>(dg.led_intensity[2])};
  // The noise-free image value of pixel (u, v), channel c.
  const auto clean = [&](int u, int v, int c) {
    const int i = v * W + u;
    float x = bg_[3 * i + c] * marker_factor_[i] * led[c];
    if (u >= sb.u0 && u <= sb.u1 && v >= sb.v0 && v <= sb.v1) x *= shade_[3 * ((v - sb.v0) * sbw + (u - sb.u0)) + c];
    return x;
  };
  image_f_.resize(static_cast<std::size_t>(N) * 3);
  if (dg.blur_sigma_px > 0) {
    // Defocus acts on the light reaching the sensor, before the camera adds its noise.
    const PixelBox all{0, 0, W - 1, H - 1};
    plane_.resize(N);
    for (int c = 0; c < 3; ++c) {
      for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) plane_[v * W + u] = clean(u, v, c);
      gaussianBlur(plane_, W, H, dg.blur_sigma_px, all, scratch_);
      for (int i = 0; i < N; ++i) image_f_[3 * i + c] = plane_[i];
    }
    lit_image_valid_ = false;  // every pixel was overwritten
  } else {
    // Relight what the last frame shaded and every marker box that changed since (relighting a
    // pixel twice gives the same value), outside this frame's shaded box, which is lit and shaded
    // in one pass.
    const auto relight = [&](int v, int u0, int u1) {
      if (u0 > u1) return;
      const int i = v * W + u0;
      litBackground(&bg_[3 * i], &marker_factor_[i], led, &image_f_[3 * i], u1 - u0 + 1);
    };
    if (!lit_image_valid_) {
      litBackground(bg_.data(), marker_factor_.data(), led, image_f_.data(), N);
      lit_image_valid_ = true;
    } else {
      for (const std::vector<PixelBox>* boxes : {&stale_boxes_, &marker_dirty_})
        for (const PixelBox& b : *boxes)
          for (int v = b.v0; v <= b.v1; ++v) {
            if (v < sb.v0 || v > sb.v1) {
              relight(v, b.u0, b.u1);
            } else {
              relight(v, b.u0, std::min(b.u1, sb.u0 - 1));
              relight(v, std::max(b.u0, sb.u1 + 1), b.u1);
            }
          }
    }
    stale_boxes_ = marker_dirty_;
    if (!sb.empty()) stale_boxes_.push_back(sb);
    for (int v = sb.v0; v <= sb.v1; ++v) {
      const int i = v * W + sb.u0;
      litShaded(&bg_[3 * i], &marker_factor_[i], led, &shade_[3 * (v - sb.v0) * sbw], &image_f_[3 * i], sbw);
    }
  }
  rgb.resize(static_cast<std::size_t>(N) * 3);
  const bool noisy = with_noise && o.noise_sigma_dn > 0;
  quantiseWithNoise(image_f_.data(), rgb.data(), 3 * N, noisy ? static_cast<float>(o.noise_sigma_dn) : 0.f,
                    noisy ? rng_.next() : 0);
  for (int i : dead_pixels_) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = 0;
  stage_ms_.image = msSince(clock);
}

void GelSightModel::pressUnderLoad(const TactileContactInput& contact, double load_N) {
  // The surface is the object's shape, and the gel is pressed as far as the load takes it. Only
  // gaps below the approach are pressed, and most presses sink the gel well under 1 mm: the shape
  // is rasterised up to that gap first, and again up to the gel's thickness when nothing was within
  // 1 mm or the approach reached it. Each frame is its input's function alone.
  const TactileGrid& g = params_.grid;
  const double t_gel = params_.gel.thickness_mm;
  constexpr double kFirstReachMm = 1.0;
  // The thin layer's shear and slopes are interpolated after the solve (indent), for the pixels it
  // pressed only (in the grasp about half of those within reach). An elastic gel's solved contact
  // may differ from the rasterised one, so its attributes come first.
  for (double reach = std::min(kFirstReachMm, t_gel);; reach = t_gel) {
    rasterizeDepth(g, contact, 2 * t_gel, truth_.depth_mm, truth_.contact_box, reach, true, raster_scratch_);
    if (elastic_) {
      interpolateWinnersAttributes(g, truth_.depth_mm, truth_.contact_box, raster_scratch_, shear_x_, shear_y_, &slopes_);
    }
    if (truth_.contact_box.empty() && reach < t_gel) continue;
    // The rasterised gaps, kept so that the press can be solved again under the field's share of
    // the load without rasterising the shape again (pressFieldUnderItsShare).
    lifted_box_ = truth_.contact_box;
    lifted_mm_.clear();
    for (int v = lifted_box_.v0; v <= lifted_box_.v1; ++v) {
      const auto row = truth_.depth_mm.begin() + v * g.width_px;
      lifted_mm_.insert(lifted_mm_.end(), row + lifted_box_.u0, row + lifted_box_.u1 + 1);
    }
    solvePress(reach, load_N);
    if (truth_.approach_mm < reach || reach >= t_gel) break;
  }
}

void GelSightModel::solvePress(double reach_mm, double load_N) {
  const TactileGrid& g = params_.grid;
  if (elastic_) {
    const ElasticPress r = elastic_->pressWithLoad(truth_.depth_mm, truth_.contact_box, reach_mm, load_N);
    truth_.approach_mm = r.approach_mm;
    truth_.solver_iterations = r.iterations;
    truth_.solver_converged = r.converged;
  } else {
    truth_.approach_mm = carryLoadOnWinklerGel(truth_.depth_mm, g.width_px, truth_.contact_box, reach_mm,
                                               params_.gel.thickness_mm, load_N, defaultNormalForceK(params_.gel),
                                               g.mm_per_px * g.mm_per_px);
  }
  truth_.reach_mm = reach_mm;
  truth_.field_load_N = load_N;
}

void GelSightModel::pressFieldUnderItsShare(const TactileContactInput& contact) {
  // Inside a wider load window, a press that reaches the surface outside the field (a contact
  // running past its edge, or a second one on the pad's margin) carries part of the load there:
  // the field is pressed again under its share. A contact within the field keeps its first press,
  // bit for bit.
  const TactileGrid& g = params_.grid;
  const Eigen::Vector2d& window = contact.load_window_half_mm;
  const bool wider = window.x() > 0.5 * g.widthMm() || window.y() > 0.5 * g.heightMm();
  if (!wider || contact.normal_load_N <= 0) return;
  if (truth_.contact_box.empty()) {  // pressed under the whole load, the field is not touched:
    truth_.field_load_N = 0;         // the load is all outside it
    return;
  }
  // Pressed to the field's border, or at a surface vertex beyond it (the pressed region may end
  // between the refined surface's vertices, ~0.6 mm apart, just past the border).
  const PixelBox& b = truth_.contact_box;
  const bool at_border = b.u0 == 0 || b.v0 == 0 || b.u1 == g.width_px - 1 || b.v1 == g.height_px - 1;
  // The thin layer touches wherever the gap is below the approach; an elastic gel, which bulges
  // around the contact, only where it is below about half of it (Hertz: a^2 = R delta, where the
  // gap r^2 / 2R is delta / 2).
  const double touching_gap = elastic_ ? 0.5 * truth_.approach_mm : truth_.approach_mm;
  if (!at_border && !pressReachesBeyondField(g, contact, window, touching_gap)) return;
  const double share = fieldLoadShare(g, contact, window, params_.gel.thickness_mm, defaultNormalForceK(params_.gel),
                                      load_share_scratch_, truth_.approach_mm);
  if (share >= 1) return;
  // The same rasterised gaps, solved again under the share (a smaller load sinks less: still
  // within the reach they were rasterised to).
  truth_.contact_box = lifted_box_;
  const float* src = lifted_mm_.data();
  for (int v = lifted_box_.v0; v <= lifted_box_.v1; ++v) {
    const int n = lifted_box_.u1 - lifted_box_.u0 + 1;
    std::copy(src, src + n, truth_.depth_mm.begin() + v * g.width_px + lifted_box_.u0);
    src += n;
  }
  solvePress(truth_.reach_mm, share * contact.normal_load_N);
}

void GelSightModel::indent(const TactileContactInput& contact) {
  const TactileGrid& g = params_.grid;
  const double t_gel = params_.gel.thickness_mm;
  truth_.approach_mm = truth_.reach_mm = truth_.field_load_N = 0;
  truth_.solver_iterations = 0;
  truth_.solver_converged = true;
  if (contact.normal_load_N >= 0) {
    pressUnderLoad(contact, contact.normal_load_N);
    pressFieldUnderItsShare(contact);
    if (!elastic_)
      interpolateWinnersAttributes(g, truth_.depth_mm, truth_.contact_box, raster_scratch_, shear_x_, shear_y_, &slopes_);
    return;
  }
  rasterizeIndentation(g, contact, t_gel, truth_.depth_mm, shear_x_, shear_y_, truth_.contact_box, 0.0, &slopes_,
                       &raster_scratch_);
  if (elastic_) {
    const ElasticPress r = elastic_->pressByOverlap(truth_.depth_mm, truth_.contact_box);
    truth_.approach_mm = r.approach_mm;
    truth_.solver_iterations = r.iterations;
    truth_.solver_converged = r.converged;
  }
}

TactileMsg GelSightModel::sense(TimeUs capture_us, const TactileContactInput& contact) {
  TWIN_DEMAND(!started_ || capture_us >= last_us_, "tactile frames must be captured in time order");
  const TactileGrid& g = params_.grid;
  const int W = g.width_px;
  auto clock = std::chrono::steady_clock::now();
  indent(contact);
  stage_ms_.indentation = msSince(clock);

  // Gel spreading: clear the previous spread region, copy the new imprint, blur it.
  std::vector<float>& gd = truth_.gel_depth_mm;
  for (int v = gel_box_.v0; v <= gel_box_.v1; ++v)
    std::fill(gd.begin() + v * W + gel_box_.u0, gd.begin() + v * W + gel_box_.u1 + 1, 0.f);
  // The thin layer is deformed where it is pressed; the elastic gel's surface sinks around that too.
  const PixelBox& cb = truth_.contact_box;
  const PixelBox& deformed = elastic_ ? elastic_->surfaceBox() : cb;
  const std::vector<float>& surface = elastic_ ? elastic_->surfaceMm() : truth_.depth_mm;
  for (int v = deformed.v0; v <= deformed.v1; ++v)
    std::copy(surface.begin() + v * W + deformed.u0, surface.begin() + v * W + deformed.u1 + 1, gd.begin() + v * W + deformed.u0);
  const double sigma_px = params_.gel.spread_sigma_mm / g.mm_per_px;
  gel_box_ = gaussianBlur(gd, W, g.height_px, sigma_px, deformed, scratch_);
  spreadSlopes(contact, sigma_px);
  stage_ms_.spreading = msSince(clock);

  // Velocity mode: integrate the object's in-plane motion from the frame contact began.
  const bool touching = !cb.empty();
  const double dt_s = started_ ? toSeconds(capture_us - last_us_) : 0.0;
  if (touching && was_in_contact_) {
    shift_mm_ += contact.surface_velocity_G_mm_s * dt_s;
    angle_rad_ += contact.surface_angular_velocity_rad_s * dt_s;
  } else {
    shift_mm_.setZero();
    angle_rad_ = 0;
  }
  was_in_contact_ = touching;
  started_ = true;
  last_us_ = capture_us;
  truth_.integrated_shift_G_mm = shift_mm_;

  computeMarkerPositions(contact);
  stage_ms_.markers = msSince(clock);  // renderImage adds the dots'
  TactileMsg msg;
  msg.capture_us = capture_us;
  msg.finger = finger_;
  msg.width_px = W;
  msg.height_px = g.height_px;
  msg.mm_per_px = g.mm_per_px;
  renderImage(msg.rgb, true);
  clock = std::chrono::steady_clock::now();
  features_.extract(msg, diag_);
  stage_ms_.features = msSince(clock);
  return msg;
}

}  // namespace twin
