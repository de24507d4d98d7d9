//! The TOML file of a [`RossBearing`]: the layout that ROSS's `BearingElement.load()`
//! reads and `BearingElement.save()` writes.

use super::{RossBearing, RossError};
use std::f64::consts::PI;

/// Where a ROSS coefficient comes from.
#[derive(Clone, Copy)]
enum Slot {
    Stiffness(usize, usize),
    Damping(usize, usize),
    /// Not filled by this export (axial and mass terms).
    Zero,
}

/// ROSS's coefficient keys in the order of `BearingElement.save()` (alphabetical), with
/// the ROSS-frame entry each holds.
const ROSS_COEFFICIENTS: [(&str, Slot); 15] = [
    ("cxx", Slot::Damping(0, 0)),
    ("cxy", Slot::Damping(0, 1)),
    ("cyx", Slot::Damping(1, 0)),
    ("cyy", Slot::Damping(1, 1)),
    ("czz", Slot::Zero),
    ("kxx", Slot::Stiffness(0, 0)),
    ("kxy", Slot::Stiffness(0, 1)),
    ("kyx", Slot::Stiffness(1, 0)),
    ("kyy", Slot::Stiffness(1, 1)),
    ("kzz", Slot::Zero),
    ("mxx", Slot::Zero),
    ("mxy", Slot::Zero),
    ("myx", Slot::Zero),
    ("myy", Slot::Zero),
    ("mzz", Slot::Zero),
];

impl RossBearing {
    /// The TOML section name, `BearingElement_<tag>`.
    pub fn section(&self) -> String {
        format!("BearingElement_{}", self.tag)
    }

    /// A coefficient by ROSS name (`kxx` .. `cyy`): `[speed][frequency]` (`None` for the
    /// names this export leaves at zero, `kzz`, `czz` and the masses, and unknown names).
    pub fn coefficient(&self, name: &str) -> Option<&Vec<Vec<f64>>> {
        let (_, slot) = ROSS_COEFFICIENTS.iter().find(|(n, _)| *n == name)?;
        match *slot {
            Slot::Stiffness(i, j) => Some(&self.stiffness[i][j]),
            Slot::Damping(i, j) => Some(&self.damping[i][j]),
            Slot::Zero => None,
        }
    }

    /// The file that `ross.BearingElement.load(path)` reads: `comment` (each line prefixed
    /// with `# `), then one `[BearingElement_<tag>]` table with the keys that ROSS 3.1's
    /// `BearingElement.save()` writes, sorted as it sorts them: the 15 coefficients (those
    /// this export does not fill, `kzz`, `czz` and the masses, are 0), `color`,
    /// `frequency` (a 2-D table only), `interpolation`, `n`, `scale_factor`, `speed`
    /// (rad/s) and `tag`. A coefficient is a list over speed, or for a 2-D table a
    /// `len(speed) x len(frequency)` nested list.
    pub fn to_toml(&self, comment: &str) -> String {
        let two_d = self.frequency_rad_s.is_some();
        let n_s = self.speed_rad_s.len();
        let n_f = self.frequency_rad_s.as_ref().map_or(1, Vec::len);
        let value = |m: &Vec<Vec<f64>>| -> toml::Value {
            if two_d {
                toml::Value::Array(m.iter().map(|row| floats(row)).collect())
            } else {
                floats(&m.iter().map(|row| row[0]).collect::<Vec<_>>())
            }
        };
        let zeros = vec![vec![0.0; n_f]; n_s];
        let mut t = toml::Table::new();
        for (name, slot) in ROSS_COEFFICIENTS {
            let m = match slot {
                Slot::Stiffness(i, j) => &self.stiffness[i][j],
                Slot::Damping(i, j) => &self.damping[i][j],
                Slot::Zero => &zeros,
            };
            t.insert(name.to_string(), value(m));
        }
        t.insert("color".into(), "#355d7a".into());
        if let Some(f) = &self.frequency_rad_s {
            t.insert("frequency".into(), floats(f));
        }
        t.insert("interpolation".into(), "pchip".into());
        t.insert("n".into(), toml::Value::Integer(self.node as i64));
        t.insert("scale_factor".into(), toml::Value::Integer(1));
        t.insert("speed".into(), floats(&self.speed_rad_s));
        t.insert("tag".into(), self.tag.clone().into());
        let mut root = toml::Table::new();
        root.insert(self.section(), toml::Value::Table(t));
        let mut out = String::new();
        for line in comment.lines() {
            out.push_str("# ");
            out.push_str(line);
            out.push('\n');
        }
        // Serializing a table of numbers, strings and arrays cannot fail.
        out.push_str(&toml::to_string(&root).unwrap_or_default());
        out
    }

    /// Read a file written by [`to_toml`](Self::to_toml) (or by ROSS's `save()` for a
    /// table over speed, or speed and frequency): the first section, which must be
    /// `BearingElement_<tag>`. Sommerfeld numbers are not in the file (NaN).
    pub fn from_toml(text: &str) -> Result<RossBearing, RossError> {
        let bad = |m: String| RossError::BadToml(m);
        let root: toml::Table = text.parse().map_err(|e| bad(format!("{e}")))?;
        let (section, t) = root.iter().next().ok_or_else(|| bad("no section".into()))?;
        let tag = section
            .strip_prefix("BearingElement_")
            .ok_or_else(|| bad(format!("section {section:?} is not BearingElement_<tag>")))?
            .to_string();
        let t = t
            .as_table()
            .ok_or_else(|| bad(format!("{section} is not a table")))?;
        let list = |key: &str| -> Result<Vec<f64>, RossError> {
            let a = t
                .get(key)
                .and_then(|v| v.as_array())
                .ok_or_else(|| bad(format!("{key} is missing or not a list")))?;
            a.iter()
                .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                .collect::<Option<Vec<f64>>>()
                .ok_or_else(|| bad(format!("{key} holds a non-number")))
        };
        let speed_rad_s = list("speed")?;
        let frequency_rad_s = if t.contains_key("frequency") {
            Some(list("frequency")?)
        } else {
            None
        };
        let n_s = speed_rad_s.len();
        let n_f = frequency_rad_s.as_ref().map_or(1, Vec::len);
        let matrix = |key: &str| -> Result<Vec<Vec<f64>>, RossError> {
            let rows = if frequency_rad_s.is_some() {
                let a = t
                    .get(key)
                    .and_then(|v| v.as_array())
                    .ok_or_else(|| bad(format!("{key} is missing or not a list")))?;
                let mut rows = Vec::with_capacity(a.len());
                for row in a {
                    let r = row
                        .as_array()
                        .ok_or_else(|| bad(format!("{key} is not a nested list")))?
                        .iter()
                        .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                        .collect::<Option<Vec<f64>>>()
                        .ok_or_else(|| bad(format!("{key} holds a non-number")))?;
                    rows.push(r);
                }
                rows
            } else {
                list(key)?.into_iter().map(|v| vec![v]).collect()
            };
            if rows.len() != n_s || rows.iter().any(|r| r.len() != n_f) {
                return Err(bad(format!(
                    "{key} is not {n_s} x {n_f} (len(speed) x len(frequency))"
                )));
            }
            Ok(rows)
        };
        let node = t
            .get("n")
            .and_then(|v| v.as_integer())
            .ok_or_else(|| bad("n is missing or not an integer".into()))?;
        Ok(RossBearing {
            tag,
            node: usize::try_from(node).map_err(|_| bad(format!("n = {node}")))?,
            speed_rpm: speed_rad_s.iter().map(|w| w * 60.0 / (2.0 * PI)).collect(),
            sommerfeld: vec![f64::NAN; n_s],
            stiffness: [
                [matrix("kxx")?, matrix("kxy")?],
                [matrix("kyx")?, matrix("kyy")?],
            ],
            damping: [
                [matrix("cxx")?, matrix("cxy")?],
                [matrix("cyx")?, matrix("cyy")?],
            ],
            speed_rad_s,
            frequency_rad_s,
            freq_ratio: None,
        })
    }
}

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|&x| toml::Value::Float(x)).collect())
}
