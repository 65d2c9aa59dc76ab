//! A scene as glTF 2.0 binary (`.glb`): one node per body with its shapes
//! as one mesh in its frame, one node per force arrow, and one animation
//! with a translation and a rotation channel per moving node (and a scale
//! channel per arrow: its length is the force's magnitude), sampled at
//! every time of the scene and interpolated linearly between them.
//!
//! The document is gltf-json's (the crate that reads and checks glTF for
//! the `gltf` crate), so that no field of the document is written by hand;
//! the container's three headers are written here, since the `gltf`
//! crate's writer wants the whole binary chunk in memory and the channels'
//! values are streamed from the samples' store.

use crate::error::AnimationError;
use crate::record::Samples;
use crate::scene::{heat, Pose, Scene};
use crate::shape::{Shape, Vec3, Visual};
use gltf::json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use nalgebra::UnitQuaternion;
use std::collections::BTreeMap;
use std::io::Write;

/// The prefix of a force arrow's node name (then the joint's name).
pub const ARROW_PREFIX: &str = "force: ";

/// The longest arrow, for the largest force of the run, as a share of the
/// mechanism's size.
pub const ARROW_LENGTH: f64 = 0.35;

/// Data of the binary chunk, each piece aligned to four bytes, with the
/// document's views and accessors over it.
struct Writer {
    root: json::Root,
    bin: Vec<u8>,
}

impl Writer {
    fn view(
        &mut self,
        bytes: &[u8],
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            extensions: None,
            extras: Default::default(),
            name: None,
            target: target.map(Valid),
        })
    }

    /// An accessor of f32 vectors of `width` components (1: scalars), with
    /// their bounds when `bounds`.
    fn floats(
        &mut self,
        values: &[f32],
        width: usize,
        bounds: bool,
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::Accessor> {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, target);
        let (min, max) = if bounds {
            let mut lo = vec![f32::INFINITY; width];
            let mut hi = vec![f32::NEG_INFINITY; width];
            for c in values.chunks_exact(width) {
                for k in 0..width {
                    lo[k] = lo[k].min(c[k]);
                    hi[k] = hi[k].max(c[k]);
                }
            }
            (Some(json::Value::from(lo)), Some(json::Value::from(hi)))
        } else {
            (None, None)
        };
        let type_ = match width {
            1 => json::accessor::Type::Scalar,
            3 => json::accessor::Type::Vec3,
            _ => json::accessor::Type::Vec4,
        };
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(values.len() / width),
            component_type: Valid(json::accessor::GenericComponentType(
                json::accessor::ComponentType::F32,
            )),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    fn material(&mut self, name: &str, v: &Visual) -> json::Index<json::Material> {
        let c = v.colour.map(|x| x.clamp(0.0, 1.0) as f32);
        let glow = v.glow.clamp(0.0, 1.0) as f32;
        self.root.push(json::Material {
            alpha_mode: Valid(if c[3] < 1.0 {
                json::material::AlphaMode::Blend
            } else {
                json::material::AlphaMode::Opaque
            }),
            double_sided: c[3] < 1.0,
            name: Some(name.to_string()),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor(c),
                metallic_factor: json::material::StrengthFactor(0.1),
                roughness_factor: json::material::StrengthFactor(0.6),
                ..Default::default()
            },
            emissive_factor: json::material::EmissiveFactor([
                c[0] * glow,
                c[1] * glow,
                c[2] * glow,
            ]),
            ..Default::default()
        })
    }

    /// One primitive per shape, its vertices in the node's frame.
    fn mesh(&mut self, name: &str, visuals: &[Visual]) -> Option<json::Index<json::Mesh>> {
        let mut primitives = Vec::new();
        for (k, v) in visuals.iter().enumerate() {
            let triangles = v.shape.triangles();
            if triangles.is_empty() {
                continue;
            }
            let mut positions = Vec::with_capacity(triangles.len() * 9);
            let mut normals = Vec::with_capacity(triangles.len() * 9);
            for t in &triangles {
                for (p, n) in t {
                    let p = v.position_b + v.rot_bs * p;
                    let n = (v.rot_bs * n).normalize();
                    positions.extend(p.iter().map(|&x| x as f32));
                    normals.extend(unit_f32(n));
                }
            }
            let pos = self.floats(&positions, 3, true, Some(json::buffer::Target::ArrayBuffer));
            let nor = self.floats(&normals, 3, false, Some(json::buffer::Target::ArrayBuffer));
            let material = self.material(&format!("{name} {k}"), v);
            let mut attributes = BTreeMap::new();
            attributes.insert(Valid(json::mesh::Semantic::Positions), pos);
            attributes.insert(Valid(json::mesh::Semantic::Normals), nor);
            primitives.push(json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: Default::default(),
                indices: None,
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: None,
            });
        }
        if primitives.is_empty() {
            return None;
        }
        Some(self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(name.to_string()),
            primitives,
            weights: None,
        }))
    }
}

/// A unit normal in f32 components whose length is 1 to f32 precision.
fn unit_f32(n: Vec3) -> [f32; 3] {
    let f = [n.x as f32, n.y as f32, n.z as f32];
    let len = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    f.map(|x| x / len)
}

/// A quaternion as glTF writes it, [x, y, z, w], on the same side as the
/// previous one (so that linear interpolation takes the short way).
fn quaternion(q: &UnitQuaternion<f64>, previous: Option<[f32; 4]>) -> [f32; 4] {
    let c = q.coords;
    let mut v = [c.x as f32, c.y as f32, c.z as f32, c.w as f32];
    if let Some(p) = previous {
        if p.iter().zip(&v).map(|(a, b)| a * b).sum::<f32>() < 0.0 {
            v = v.map(|x| -x);
        }
    }
    let len = v.iter().map(|x| x * x).sum::<f32>().sqrt();
    v.map(|x| x / len)
}

fn node_pose(pose: &Pose) -> ([f32; 3], [f32; 4]) {
    (
        pose.position_w.map(|x| x as f32).into(),
        quaternion(&pose.rot_wb, None),
    )
}

/// The scene as a `.glb` file's bytes.
pub fn to_glb(scene: &Scene) -> Result<Vec<u8>, AnimationError> {
    let mut r = Samples::from_scene(scene)?;
    let mut out = Vec::new();
    write_glb(&mut r, &mut out)?;
    Ok(out)
}

/// What a channel's values are made of, read from the recorder's columns.
#[derive(Debug, Clone, Copy)]
enum Data {
    /// The sample times (and the period of a loop).
    Times,
    /// A position: three columns.
    Translation(usize),
    /// A quaternion: four columns.
    Rotation(usize),
    /// An arrow's scale from its force's magnitude (one column).
    Length(usize),
}

impl Data {
    fn columns(self) -> (usize, usize) {
        match self {
            Data::Times => (0, 1),
            Data::Translation(c) => (c, 3),
            Data::Rotation(c) => (c, 4),
            Data::Length(c) => (c, 1),
        }
    }

    /// The components of one sample of the channel.
    fn width(self) -> usize {
        match self {
            Data::Times => 1,
            Data::Translation(_) | Data::Length(_) => 3,
            Data::Rotation(_) => 4,
        }
    }

    /// One sample's f32 components from its columns' values.
    fn put(self, v: &[f64], unit: f64, shortest: f64, out: &mut Vec<u8>) {
        let mut f32s = |x: &[f32]| {
            x.iter()
                .for_each(|x| out.extend_from_slice(&x.to_le_bytes()))
        };
        match self {
            Data::Times => f32s(&[v[0] as f32]),
            Data::Translation(_) => f32s(&[v[0] as f32, v[1] as f32, v[2] as f32]),
            Data::Rotation(_) => {
                let q = [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32];
                let len = q.iter().map(|x| x * x).sum::<f32>().sqrt();
                f32s(&q.map(|x| x / len))
            }
            Data::Length(_) => f32s(&[1.0, (v[0] * unit).max(shortest) as f32, 1.0]),
        }
    }
}

/// The recorder's scene and samples as a `.glb` into `out`, the samples
/// read back from its store a block at a time: the document first (its
/// views' offsets and lengths follow from the count of samples), then the
/// binary chunk, the shapes' vertices and then each channel's values.
pub fn write_glb(rec: &mut Samples, out: &mut dyn Write) -> Result<(), AnimationError> {
    rec.seal()?;
    let size = rec.size();
    let scene = rec.scene().clone();
    let mut w = Writer {
        root: json::Root::default(),
        bin: Vec::new(),
    };
    w.root.asset = json::Asset {
        generator: Some(format!("ranotor animation {}", env!("CARGO_PKG_VERSION"))),
        version: "2.0".into(),
        ..Default::default()
    };
    let looped = scene.period.is_some();
    let rows = rec.rows();
    let count = rows + usize::from(looped);
    let (t0, t1) = rec.time_span();
    let last = scene.period.unwrap_or(t1);
    // The channels' values, in the order of their views after the shapes'.
    let mut deferred: Vec<(json::Index<json::buffer::View>, Data)> = Vec::new();
    let mut later = 0usize;
    let mut accessor = |w: &mut Writer, data: Data, bounds: Option<(f32, f32)>| {
        let width = data.width();
        let bytes = count * width * 4;
        let view = w.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes),
            byte_offset: Some(USize64::from(later)),
            byte_stride: None,
            extensions: None,
            extras: Default::default(),
            name: None,
            target: None,
        });
        later += bytes;
        deferred.push((view, data));
        let type_ = match width {
            1 => json::accessor::Type::Scalar,
            3 => json::accessor::Type::Vec3,
            _ => json::accessor::Type::Vec4,
        };
        w.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(
                json::accessor::ComponentType::F32,
            )),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min: bounds.map(|(lo, _)| json::Value::from(vec![lo])),
            max: bounds.map(|(_, hi)| json::Value::from(vec![hi])),
            name: None,
            normalized: false,
            sparse: None,
        })
    };
    let input = accessor(&mut w, Data::Times, Some((t0 as f32, last as f32)));
    let mut nodes = Vec::new();
    let mut channels = Vec::new();
    let mut samplers = Vec::new();
    let mut channel = |node: json::Index<json::Node>,
                       path: json::animation::Property,
                       output: json::Index<json::Accessor>| {
        let s = json::Index::push(
            &mut samplers,
            json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Valid(json::animation::Interpolation::Linear),
                output,
            },
        );
        channels.push(json::animation::Channel {
            sampler: s,
            target: json::animation::Target {
                extensions: None,
                extras: Default::default(),
                node,
                path: Valid(path),
            },
            extensions: None,
            extras: Default::default(),
        });
    };
    for (k, b) in scene.bodies.iter().enumerate() {
        let mesh = w.mesh(&b.name, &b.visuals);
        let m = rec.moving().iter().position(|&i| i == k);
        let (translation, rotation) = node_pose(&m.map_or(b.rest, |m| rec.first_pose(m)));
        let node = w.root.push(json::Node {
            mesh,
            name: Some(b.name.clone()),
            translation: Some(translation),
            rotation: Some(json::scene::UnitQuaternion(rotation)),
            ..Default::default()
        });
        nodes.push(node);
        let Some(m) = m else {
            continue;
        };
        let c = rec.body_column(m);
        let t = accessor(&mut w, Data::Translation(c), None);
        channel(node, json::animation::Property::Translation, t);
        let r = accessor(&mut w, Data::Rotation(c + 3), None);
        channel(node, json::animation::Property::Rotation, r);
    }
    let largest = rec.largest_force();
    let unit = if largest > 0.0 {
        ARROW_LENGTH * size / largest
    } else {
        0.0
    };
    let shortest = 1e-6 * size;
    let width = 0.008 * size;
    for (a, arrow) in scene.arrows.iter().enumerate() {
        let peak = rec.peaks()[a];
        let colour = heat(if largest > 0.0 { peak / largest } else { 0.0 });
        let shaft = Visual::along(
            Shape::Cylinder {
                radius: width,
                length: 0.75,
            },
            Vec3::y() * 0.375,
            Vec3::y(),
            colour,
        );
        let head = Visual::along(
            Shape::Cone {
                radius: 2.5 * width,
                length: 0.25,
            },
            Vec3::y() * 0.75,
            Vec3::y(),
            colour,
        );
        let name = format!("{ARROW_PREFIX}{}", arrow.name);
        let mesh = w.mesh(&name, &[shaft, head]);
        let c = rec.arrow_column(a);
        let f = &rec.first()[c..c + 8];
        let q = [f[3] as f32, f[4] as f32, f[5] as f32, f[6] as f32];
        let len = q.iter().map(|x| x * x).sum::<f32>().sqrt();
        let node = w.root.push(json::Node {
            mesh,
            name: Some(name),
            translation: Some([f[0] as f32, f[1] as f32, f[2] as f32]),
            rotation: Some(json::scene::UnitQuaternion(q.map(|x| x / len))),
            scale: Some([1.0, (f[7] * unit).max(shortest) as f32, 1.0]),
            ..Default::default()
        });
        nodes.push(node);
        let t = accessor(&mut w, Data::Translation(c), None);
        channel(node, json::animation::Property::Translation, t);
        let r = accessor(&mut w, Data::Rotation(c + 3), None);
        channel(node, json::animation::Property::Rotation, r);
        let s = accessor(&mut w, Data::Length(c + 7), None);
        channel(node, json::animation::Property::Scale, s);
    }
    if !channels.is_empty() {
        w.root.push(json::Animation {
            extensions: None,
            extras: Default::default(),
            channels,
            name: Some(if looped {
                format!("{} (loop)", scene.clip)
            } else {
                scene.clip.clone()
            }),
            samplers,
        });
    }
    let scene_index = w.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some(scene.name.clone()),
        nodes,
    });
    w.root.scene = Some(scene_index);
    while w.bin.len() % 4 != 0 {
        w.bin.push(0);
    }
    // The channels' views follow the shapes' data.
    let shapes = w.bin.len();
    for (view, _) in &deferred {
        let v = &mut w.root.buffer_views[view.value()];
        let at = v.byte_offset.map_or(0, |o| o.0 as usize);
        v.byte_offset = Some(USize64::from(shapes + at));
    }
    let bin_length = shapes + later;
    w.root.push(json::Buffer {
        byte_length: USize64::from(bin_length),
        extensions: None,
        extras: Default::default(),
        name: None,
        uri: None,
    });
    let text = json::serialize::to_string(&w.root)
        .map_err(|e| AnimationError::Scene(format!("the glTF document: {e}")))?;
    let json_length = text.len().div_ceil(4) * 4;
    let too_big = || {
        AnimationError::Scene(
            "the animation exceeds the 4 GiB of a .glb: write fewer samples".into(),
        )
    };
    let length = u32::try_from(12 + 8 + json_length + 8 + bin_length).map_err(|_| too_big())?;
    // The container (glTF 2.0, "Binary glTF Layout"): a header, the JSON
    // chunk padded with spaces, the binary chunk (its pieces all 4-aligned).
    let io = |e: std::io::Error| AnimationError::Scene(format!("writing the .glb: {e}"));
    let mut head = Vec::with_capacity(20 + json_length + 8);
    head.extend_from_slice(b"glTF");
    head.extend_from_slice(&2u32.to_le_bytes());
    head.extend_from_slice(&length.to_le_bytes());
    head.extend_from_slice(&(json_length as u32).to_le_bytes());
    head.extend_from_slice(b"JSON");
    head.extend_from_slice(text.as_bytes());
    head.resize(20 + json_length, b' ');
    head.extend_from_slice(&(bin_length as u32).to_le_bytes());
    head.extend_from_slice(b"BIN\0");
    out.write_all(&head).map_err(io)?;
    out.write_all(&w.bin).map_err(io)?;
    let mut bytes = Vec::new();
    for (_, data) in deferred {
        let (column, width) = data.columns();
        rec.read(column, width, |values| {
            bytes.clear();
            for v in values.chunks_exact(width) {
                data.put(v, unit, shortest, &mut bytes);
            }
            out.write_all(&bytes).map_err(io)
        })?;
        if looped {
            // The loop's closing sample: the first, at the period, its
            // rotation on the side of the last.
            bytes.clear();
            let first = &rec.first()[column..column + width];
            match data {
                Data::Times => data.put(&[last], unit, shortest, &mut bytes),
                Data::Rotation(c) => {
                    let p = rec.last_quaternion(c - 3);
                    let dot: f64 = p.iter().zip(first).map(|(a, b)| a * b).sum();
                    let q: Vec<f64> = first
                        .iter()
                        .map(|&x| if dot < 0.0 { -x } else { x })
                        .collect();
                    data.put(&q, unit, shortest, &mut bytes)
                }
                _ => data.put(first, unit, shortest, &mut bytes),
            }
            out.write_all(&bytes).map_err(io)?;
        }
    }
    Ok(())
}
