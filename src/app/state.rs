//! The persisted state of the explorer.

use crate::model::{ModelKind, ModelParams};
use serde::{Deserialize, Serialize};

/// The (V, L) window of a stability chart.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChartWindow {
    /// V range.
    pub v: (f64, f64),
    /// L range.
    pub l: (f64, f64),
}

impl ChartWindow {
    /// The seed's figure window for each model: Fig 3.2(a) rigid, Fig 4.4/4.6 brush, Fig 4.10 strings.
    pub fn default_for(kind: ModelKind) -> Self {
        match kind {
            ModelKind::Rigid => ChartWindow {
                v: (0.0, 25.0),
                l: (0.0, 5.0),
            },
            ModelKind::Brush => ChartWindow {
                v: (0.0, 0.6),
                l: (-1.0, 4.0),
            },
            ModelKind::String | ModelKind::Steer => ChartWindow {
                v: (0.0, 0.5),
                l: (0.0, 6.0),
            },
        }
    }
}

/// Everything the user set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExplorerState {
    /// The model and its dimensionless parameters; (V, L) is the operating point.
    pub params: ModelParams,
    /// The chart window of the current model.
    pub window: ChartWindow,
    /// Label regions with their unstable-root count.
    pub show_counts: bool,
    /// Dark theme.
    #[serde(default)]
    pub dark: bool,
    /// Large fonts for a classroom projector.
    #[serde(default)]
    pub projector: bool,
}

impl Default for ExplorerState {
    fn default() -> Self {
        ExplorerState::for_model(ModelKind::String)
    }
}

impl ExplorerState {
    /// Defaults for a model.
    pub fn for_model(kind: ModelKind) -> Self {
        ExplorerState {
            params: ModelParams::new(kind),
            window: ChartWindow::default_for(kind),
            show_counts: true,
            dark: false,
            projector: false,
        }
    }

    /// Switches model, keeping ζ.
    pub fn set_model(&mut self, kind: ModelKind) {
        if kind != self.params.kind {
            let zeta = self.params.zeta;
            *self = ExplorerState {
                show_counts: self.show_counts,
                dark: self.dark,
                projector: self.projector,
                ..ExplorerState::for_model(kind)
            };
            self.params.zeta = zeta;
        }
    }

    /// The parameters a chart depends on (V and L are the chart's axes, not inputs).
    pub fn chart_key(&self) -> (ModelParams, ChartWindow) {
        (self.params.at(1.0, 1.0), self.window)
    }
}
