// The mission's "view" section (core ViewSpec, file units) <-> the renderer's ViewSettings: the
// one place the two are converted.
#pragma once

#include "core/mission/mission.hpp"
#include "ui/render/view_settings.hpp"

namespace vizir::render {

ViewKind toRenderKind(vizir::ViewKind k);
vizir::ViewKind toSpecKind(ViewKind k);

ViewSettings toViewSettings(const ViewSpec& spec);
/// A view other than free keeps no free camera (the file has no free_* keys for it): those
/// fields take their defaults, so the spec is what the file would give back.
ViewSpec toViewSpec(const ViewSettings& view);

/// The view a mission asks for: its "view" section, or the defaults of an orbit view.
ViewSettings viewSettingsOf(const Mission& m);

/// `own` with its kind replaced by `kind` (vizir-cli render --view): `own` itself when the kind
/// is its own, else the defaults of `kind`; nullopt for a free view asked of a view that is not
/// free (a free view needs its camera).
std::optional<ViewSettings> withKind(const ViewSettings& own, ViewKind kind);

}  // namespace vizir::render
