// From a Camera and a snapshot to the world rectangle a picture shows and the transforms the
// passes use (world -> normalised device coordinates, pixels -> NDC).
#pragma once

#include "core/snapshot.hpp"
#include "render/gl_bindings.hpp"
#include "render/render_settings.hpp"

namespace crater {

/// The world rectangle shown in a viewport of the image. Passes get positions relative to
/// (centre_x, centre_y) as floats, so precision does not depend on where the box lies.
struct View {
  double centre_x = 0.0, centre_y = 0.0;  ///< [m]
  double pixels_per_metre = 1.0;          ///< [px/m], the same along x and y
  int image_width = 1, image_height = 1;  ///< the whole image [px]
  /// The viewport the world is fitted into [px from the top-left]; the overlay's colour bar
  /// sits to its right.
  int viewport_x = 0, viewport_y = 0, viewport_width = 1, viewport_height = 1;
  /// Where the box (or, in free space, the bodies) lies on the image, clipped to the viewport
  /// [px from the top-left]: the overlay sets its scale bar and colour bar beside it.
  double content_left = 0, content_top = 0, content_right = 1, content_bottom = 1;

  /// World position [m] to pixel [px from top-left of the image].
  double pixelX(double x) const;
  double pixelY(double y) const;
  double worldWidth() const { return viewport_width / pixels_per_metre; }

  /// The View uniform block. The y axis is flipped against GL's convention so that GL's
  /// bottom-up read-back gives the image top row first, with no copy to turn it over.
  binding::ViewBlock block() const;
};

/// The view for this snapshot: the camera's rectangle fitted, aspect kept, into the
/// viewport [x, x + w) x [y, y + h) of a width x height image.
View makeView(const Camera& camera, const Snapshot& snapshot, int width, int height,
              int viewport_x, int viewport_y, int viewport_width, int viewport_height);

/// Index of the first projectile in the snapshot, or -1.
int firstProjectile(const Snapshot& snapshot);

}  // namespace crater
