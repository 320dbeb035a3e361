//! The vehicle file (issue 11): every field of an [`ExtendedCar`] as one JSON object, with the
//! unit system stated in the file, `"units": "us"` (lb, ft, mph, Hz) or `"units": "si"` (kg, m,
//! km/h, Hz). An optional `"name"` is a free text. Keys of the other unit system, unknown keys,
//! repeated keys, missing keys and values of the wrong type or out of range are refused, each
//! naming its key (and the range, in the file's units). Frequencies are in Hz and damping ratios
//! are plain numbers in both systems; a weight W in lb is the mass W × 0.45359237 kg (only
//! the weight ratios and W/G enter the model). `speed_mph` / `speed_km_h` (the train speed for
//! the axles' delays; left out = no delay) and `fb_free_free_hz` (the measured free-free
//! bending frequency, replacing the paper's `fb_hz`) are optional.
//!
//! | US key | SI key | field |
//! |---|---|---|
//! | `car_weight_lb` | `car_mass_kg` | body W (M = W/G) |
//! | `transformer_weight_lb` | `transformer_mass_kg` | transformer W_g (0 = none) |
//! | `length_ft` | `length_m` | L |
//! | `truck_ft` | `truck_m` | x_t, each truck centre from its car end |
//! | `fs_hz`, `fb_hz`, `fg_hz` | same | the paper's f_s, f_B, f_g |
//! | `ng`, `ns` | same | the paper's n_g, n_s (n_s per truck relative to M ω_s) |
//! | `pitch_radius_ft` | `pitch_radius_m` | body pitch radius of gyration r |
//! | `nb` | same | bending damping ratio n_B |
//! | `transformer_x_ft` | `transformer_x_m` | x_g from the front end |
//! | `bogie_weight_lb` | `bogie_mass_kg` | one bogie W_t (0 = massless, rigid primary) |
//! | `bogie_radius_ft` | `bogie_radius_m` | bogie pitch radius of gyration r_t |
//! | `axle_spacing_ft` | `axle_spacing_m` | wheelbase 2a (0 = one input per truck) |
//! | `fp_hz`, `np` | same | primary f_p and n_p |
//! | `speed_mph` | `speed_km_h` | train speed V (optional) |
//! | `fb_free_free_hz` | same | measured free-free bending frequency (optional) |

use crate::car::extended::{ExtParameter, ExtendedCar, FB_FREE_FREE_KEY, SPEED_KEY};
use crate::car::{CarParameters, Parameter};
use crate::error::InputError;
use crate::units::{KG_PER_LB, KMH_PER_MPH, M_PER_FT};
use serde::de::{Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;
use std::fmt;

/// The unit system a vehicle file is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VehicleUnits {
    /// lb, ft, mph (the paper's).
    Us,
    /// kg, m, km/h.
    Si,
}

impl VehicleUnits {
    pub fn key(self) -> &'static str {
        match self {
            VehicleUnits::Us => "us",
            VehicleUnits::Si => "si",
        }
    }
}

/// The key naming a file's unit system.
pub const UNITS_KEY: &str = "units";
/// The optional free-text key.
pub const NAME_KEY: &str = "name";
/// The field named in a refusal of the file as a whole (not JSON, not an object).
pub const FILE_KEY: &str = "vehicle";

#[derive(Clone, Copy)]
enum Kind {
    Weight,
    Length,
    Speed,
    Plain,
}

impl Kind {
    /// The SI value of one US unit.
    fn si_per_us(self) -> f64 {
        match self {
            Kind::Weight => KG_PER_LB,
            Kind::Length => M_PER_FT,
            Kind::Speed => KMH_PER_MPH,
            Kind::Plain => 1.0,
        }
    }
}

/// One key of the file: its US and SI names, kind, the core key its value errors carry, and
/// whether it may be left out.
struct Field {
    us: &'static str,
    si: &'static str,
    kind: Kind,
    core: &'static str,
    optional: bool,
}

const fn field(
    us: &'static str,
    si: &'static str,
    kind: Kind,
    core: &'static str,
    optional: bool,
) -> Field {
    Field {
        us,
        si,
        kind,
        core,
        optional,
    }
}

/// Every key, in the order written.
const FIELDS: [Field; 19] = [
    field(
        "car_weight_lb",
        "car_mass_kg",
        Kind::Weight,
        "car_lb",
        false,
    ),
    field(
        "transformer_weight_lb",
        "transformer_mass_kg",
        Kind::Weight,
        "tr_lb",
        false,
    ),
    field("length_ft", "length_m", Kind::Length, "length_ft", false),
    field("truck_ft", "truck_m", Kind::Length, "truck_ft", false),
    field("fs_hz", "fs_hz", Kind::Plain, "fs", false),
    field("fb_hz", "fb_hz", Kind::Plain, "fb", false),
    field("fg_hz", "fg_hz", Kind::Plain, "fg", false),
    field("ng", "ng", Kind::Plain, "ng", false),
    field("ns", "ns", Kind::Plain, "ns", false),
    field(
        "pitch_radius_ft",
        "pitch_radius_m",
        Kind::Length,
        "pitch_radius_ft",
        false,
    ),
    field("nb", "nb", Kind::Plain, "nb", false),
    field(
        "transformer_x_ft",
        "transformer_x_m",
        Kind::Length,
        "transformer_x_ft",
        false,
    ),
    field(
        "bogie_weight_lb",
        "bogie_mass_kg",
        Kind::Weight,
        "bogie_lb",
        false,
    ),
    field(
        "bogie_radius_ft",
        "bogie_radius_m",
        Kind::Length,
        "bogie_radius_ft",
        false,
    ),
    field(
        "axle_spacing_ft",
        "axle_spacing_m",
        Kind::Length,
        "axle_spacing_ft",
        false,
    ),
    field("fp_hz", "fp_hz", Kind::Plain, "fp", false),
    field("np", "np", Kind::Plain, "np", false),
    field("speed_mph", "speed_km_h", Kind::Speed, SPEED_KEY, true),
    field(
        "fb_free_free_hz",
        "fb_free_free_hz",
        Kind::Plain,
        FB_FREE_FREE_KEY,
        true,
    ),
];

impl Field {
    fn name(&self, units: VehicleUnits) -> &'static str {
        match units {
            VehicleUnits::Us => self.us,
            VehicleUnits::Si => self.si,
        }
    }

    /// The file's value of a US value.
    fn to_file(&self, units: VehicleUnits, us: f64) -> f64 {
        match units {
            VehicleUnits::Us => us,
            VehicleUnits::Si => us * self.kind.si_per_us(),
        }
    }

    fn to_us(&self, units: VehicleUnits, v: f64) -> f64 {
        match units {
            VehicleUnits::Us => v,
            VehicleUnits::Si => v / self.kind.si_per_us(),
        }
    }
}

/// The US values of every field of `car`, in [`FIELDS`] order.
fn values_us(e: &ExtendedCar) -> [Option<f64>; 19] {
    let c = &e.car;
    [
        Some(c.car_weight_lb),
        Some(c.transformer_weight_lb),
        Some(c.length_ft),
        Some(c.truck_ft),
        Some(c.fs_hz),
        Some(c.fb_hz),
        Some(c.fg_hz),
        Some(c.ng),
        Some(c.ns),
        Some(e.pitch_radius_ft),
        Some(e.nb),
        Some(e.transformer_x_ft),
        Some(e.bogie_weight_lb),
        Some(e.bogie_radius_ft),
        Some(e.axle_spacing_ft),
        Some(e.fp_hz),
        Some(e.np),
        e.speed_mph,
        e.fb_free_free_hz,
    ]
}

/// The car of US values in [`FIELDS`] order (the required ones present).
fn car_from_us(v: &[Option<f64>; 19]) -> ExtendedCar {
    let g = |i: usize| v[i].unwrap_or(f64::NAN);
    ExtendedCar {
        car: CarParameters {
            car_weight_lb: g(0),
            transformer_weight_lb: g(1),
            length_ft: g(2),
            truck_ft: g(3),
            fs_hz: g(4),
            fb_hz: g(5),
            fg_hz: g(6),
            ng: g(7),
            ns: g(8),
        },
        pitch_radius_ft: g(9),
        nb: g(10),
        transformer_x_ft: g(11),
        bogie_weight_lb: g(12),
        bogie_radius_ft: g(13),
        axle_spacing_ft: g(14),
        fp_hz: g(15),
        np: g(16),
        speed_mph: v[17],
        fb_free_free_hz: v[18],
    }
}

/// One value as read, whatever its JSON type.
#[derive(Clone, Debug, PartialEq)]
pub enum FileValue {
    Number(f64),
    Text(String),
    Null,
    /// A boolean, array or object: its kind.
    Other(&'static str),
}

impl<'de> Deserialize<'de> for FileValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = FileValue;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any value")
            }
            fn visit_f64<E>(self, v: f64) -> Result<FileValue, E> {
                Ok(FileValue::Number(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<FileValue, E> {
                Ok(FileValue::Number(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<FileValue, E> {
                Ok(FileValue::Number(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> Result<FileValue, E> {
                Ok(FileValue::Text(v.to_string()))
            }
            fn visit_bool<E>(self, _: bool) -> Result<FileValue, E> {
                Ok(FileValue::Other("a boolean"))
            }
            fn visit_unit<E>(self) -> Result<FileValue, E> {
                Ok(FileValue::Null)
            }
            fn visit_none<E>(self) -> Result<FileValue, E> {
                Ok(FileValue::Null)
            }
            fn visit_some<D2: Deserializer<'de>>(self, d: D2) -> Result<FileValue, D2::Error> {
                FileValue::deserialize(d)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<FileValue, A::Error> {
                while s.next_element::<IgnoredAny>()?.is_some() {}
                Ok(FileValue::Other("an array"))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<FileValue, A::Error> {
                while m.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
                Ok(FileValue::Other("an object"))
            }
        }
        d.deserialize_any(V)
    }
}

/// A vehicle file as read: its keys and values in order, not yet checked. Deserialize it from
/// JSON text ([`read_vehicle_json`]) or from a JavaScript object (serde-wasm-bindgen), then
/// [`VehicleFile::car`].
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleFile {
    pub entries: Vec<(String, FileValue)>,
}

impl<'de> Deserialize<'de> for VehicleFile {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = VehicleFile;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a vehicle file: one JSON object of the vehicle's keys")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<VehicleFile, A::Error> {
                let mut entries = Vec::new();
                while let Some((k, v)) = m.next_entry::<String, FileValue>()? {
                    entries.push((k, v));
                }
                Ok(VehicleFile { entries })
            }
        }
        d.deserialize_map(V)
    }
}

fn refuse(key: &str, message: impl Into<String>) -> InputError {
    InputError::new(key, message)
}

impl VehicleFile {
    /// The unit system, the name (if any) and the checked car, or the first refusal naming its
    /// key.
    pub fn read(&self) -> Result<(VehicleUnits, Option<String>, ExtendedCar), InputError> {
        let mut seen: Vec<&str> = Vec::new();
        for (k, _) in &self.entries {
            if seen.contains(&k.as_str()) {
                return Err(refuse(k, "appears twice in the vehicle file"));
            }
            seen.push(k);
        }
        let get = |key: &str| self.entries.iter().find(|(k, _)| k == key).map(|e| &e.1);
        let units = match get(UNITS_KEY) {
            Some(FileValue::Text(t)) if t == "us" => VehicleUnits::Us,
            Some(FileValue::Text(t)) if t == "si" => VehicleUnits::Si,
            Some(other) => {
                return Err(refuse(
                    UNITS_KEY,
                    format!("must be \"us\" (lb, ft, mph) or \"si\" (kg, m, km/h), got {other:?}"),
                ))
            }
            None => {
                return Err(refuse(
                    UNITS_KEY,
                    "missing: state the file's units, \"us\" (lb, ft, mph) or \"si\" (kg, m, km/h)",
                ))
            }
        };
        let name = match get(NAME_KEY) {
            None | Some(FileValue::Null) => None,
            Some(FileValue::Text(t)) => Some(t.clone()),
            Some(_) => return Err(refuse(NAME_KEY, "must be a text")),
        };
        for (k, _) in &self.entries {
            if k == UNITS_KEY || k == NAME_KEY || FIELDS.iter().any(|f| f.name(units) == k) {
                continue;
            }
            let other = match units {
                VehicleUnits::Us => VehicleUnits::Si,
                VehicleUnits::Si => VehicleUnits::Us,
            };
            let why = if FIELDS.iter().any(|f| f.name(other) == k) {
                format!(
                    "is a key of \"units\": \"{}\" files, this one is \"{}\"",
                    other.key(),
                    units.key()
                )
            } else {
                let keys: Vec<_> = FIELDS.iter().map(|f| f.name(units)).collect();
                format!("unknown key; the keys are units, name, {}", keys.join(", "))
            };
            return Err(refuse(k, why));
        }
        let mut us = [None; 19];
        for (i, f) in FIELDS.iter().enumerate() {
            let key = f.name(units);
            match get(key) {
                Some(FileValue::Number(v)) => us[i] = Some(f.to_us(units, *v)),
                None | Some(FileValue::Null) if f.optional => {}
                None => return Err(refuse(key, "missing from the vehicle file")),
                Some(v) => return Err(refuse(key, format!("must be a number, got {v:?}"))),
            }
        }
        let car = car_from_us(&us);
        check(&car, units)?;
        Ok((units, name, car))
    }
}

/// The allowed range (low, inclusive, high) of the field with core key `core` given the rest
/// of `car`, US units, where it is a plain range.
fn range_us(car: &ExtendedCar, core: &str) -> Option<(f64, bool, f64)> {
    if let Some(p) = Parameter::from_key(core) {
        return match p {
            Parameter::TransformerWeight => Some((0.0, true, crate::car::MAX_WEIGHT_LB)),
            Parameter::Truck => Some((0.0, false, 0.5 * car.car.length_ft)),
            _ => Some(car.car.range(p)),
        };
    }
    ExtParameter::from_key(core).map(|p| car.range(p))
}

/// Every value in range, each refusal naming the file's key and its range in the file's units.
fn check(car: &ExtendedCar, units: VehicleUnits) -> Result<(), InputError> {
    let v = values_us(car);
    for (i, f) in FIELDS.iter().enumerate() {
        let key = f.name(units);
        let Some(x) = v[i] else { continue };
        if !x.is_finite() {
            return Err(refuse(key, format!("must be a finite number, got {x}")));
        }
        if let Some((lo, inclusive, hi)) = range_us(car, f.core) {
            let above = if inclusive { x >= lo } else { x > lo };
            let below = if f.core == Parameter::Truck.key() {
                x < hi
            } else {
                x <= hi
            };
            if !(above && below) {
                let (lo, hi, x) = (
                    f.to_file(units, lo),
                    f.to_file(units, hi),
                    f.to_file(units, x),
                );
                let op = if inclusive { "≤" } else { "<" };
                let op_hi = if f.core == Parameter::Truck.key() {
                    "<"
                } else {
                    "≤"
                };
                return Err(refuse(
                    key,
                    format!("must be a number with {lo} {op} value {op_hi} {hi}, got {x}"),
                ));
            }
        }
    }
    car.validate().map_err(|e| {
        let key = FIELDS
            .iter()
            .find(|f| f.core == e.field)
            .map_or(e.field.as_str(), |f| f.name(units));
        let note = match units {
            VehicleUnits::Si => " (the model's US units)",
            VehicleUnits::Us => "",
        };
        refuse(key, format!("{}{note}", e.message))
    })
}

/// The vehicle file of `car` in `units`, as JSON text (every key, in the documented order;
/// numbers in Rust's shortest round-trip form).
pub fn write_vehicle_json(car: &ExtendedCar, units: VehicleUnits, name: Option<&str>) -> String {
    let mut out = format!("{{\n  \"{UNITS_KEY}\": \"{}\"", units.key());
    if let Some(n) = name {
        out += &format!(",\n  \"{NAME_KEY}\": {}", json_string(n));
    }
    for (f, v) in FIELDS.iter().zip(values_us(car)) {
        if let Some(v) = v {
            out += &format!(
                ",\n  \"{}\": {}",
                f.name(units),
                number(f.to_file(units, v))
            );
        }
    }
    out + "\n}\n"
}

/// A finite number as JSON (non-finite values, which a checked car never has, as null).
fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        "null".into()
    }
}

fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out += "\\\"",
            '\\' => out += "\\\\",
            c if (c as u32) < 0x20 => out += &format!("\\u{:04x}", c as u32),
            c => out.push(c),
        }
    }
    out + "\""
}

/// Reads a vehicle file from JSON text: its units, name and checked car, or a refusal naming
/// the key (the whole file, [`FILE_KEY`], when it is not one JSON object).
#[cfg(feature = "cli")]
pub fn read_vehicle_json(
    text: &str,
) -> Result<(VehicleUnits, Option<String>, ExtendedCar), InputError> {
    let file: VehicleFile =
        serde_json::from_str(text).map_err(|e| refuse(FILE_KEY, e.to_string()))?;
    file.read()
}
