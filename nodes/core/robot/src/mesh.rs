//! The vertices of the mesh files URDF collision elements name: STL (binary and ASCII), COLLADA
//! (`.dae`) and Wavefront OBJ. Only positions are read: a collision mesh is used as its convex
//! hull, so normals, materials and the faces' winding do not matter; only vertices that a face
//! uses count (a file's stray vertices would inflate the hull).
//!
//! COLLADA follows what RViz and MoveIt do with a robot description's meshes: node transforms
//! of the instantiated visual scene and `<unit meter>` apply, `<up_axis>` does not (ROS frames
//! are z-up whatever the authoring tool declared).

use nalgebra::{Matrix4, Point3, Rotation3, Unit, Vector3};
use std::collections::HashMap;
use std::path::Path;

/// The vertices a mesh file's faces use, in the file's frame (metres for COLLADA with a unit;
/// as stored for STL and OBJ, which carry none).
pub fn read_vertices(path: &Path) -> Result<Vec<[f64; 3]>, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let text = || {
        std::str::from_utf8(&bytes).map_err(|e| format!("{}: not UTF-8 text: {e}", path.display()))
    };
    let points = match ext.as_str() {
        "stl" => stl_vertices(&bytes),
        "dae" => dae_vertices(text()?),
        "obj" => obj_vertices(text()?),
        _ => Err(format!(
            "unsupported mesh format `.{ext}` (STL, COLLADA .dae and OBJ are read)"
        )),
    }
    .map_err(|e| format!("{}: {e}", path.display()))?;
    match points.iter().flatten().find(|v| !v.is_finite()) {
        Some(v) => Err(format!("{}: vertex coordinate {v}", path.display())),
        None => Ok(points),
    }
}

fn number<T: std::str::FromStr>(token: &str, what: &str) -> Result<T, String> {
    token
        .parse()
        .map_err(|_| format!("{what}: `{token}` is not a number"))
}

/// Binary STL when the size matches its triangle count (some binary writers also start the
/// header with `solid`), else ASCII.
fn stl_vertices(bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
    let binary_len = bytes
        .get(80..84)
        .map(|n| 84 + 50 * u32::from_le_bytes([n[0], n[1], n[2], n[3]]) as u64);
    if binary_len == Some(bytes.len() as u64) {
        let f = |b: &[u8]| f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64;
        let mut points = Vec::with_capacity(3 * (bytes.len() - 84) / 50);
        for t in bytes[84..].chunks_exact(50) {
            for at in [12, 24, 36] {
                points.push([f(&t[at..]), f(&t[at + 4..]), f(&t[at + 8..])]);
            }
        }
        return Ok(points);
    }
    let text = std::str::from_utf8(bytes).ok().filter(|t| {
        t.trim_start()
            .get(..5)
            .is_some_and(|s| s.eq_ignore_ascii_case("solid"))
    });
    let Some(text) = text else {
        return Err(match binary_len {
            Some(n) => format!(
                "binary STL of {} triangles needs {n} bytes, the file has {}",
                (n - 84) / 50,
                bytes.len()
            ),
            None => format!("{} bytes: too short for STL", bytes.len()),
        });
    };
    let mut tokens = text.split_ascii_whitespace();
    let mut points = Vec::new();
    while let Some(t) = tokens.next() {
        if t.eq_ignore_ascii_case("vertex") {
            let mut p = [0.0; 3];
            for c in &mut p {
                *c = number(tokens.next().unwrap_or(""), "ASCII STL vertex")?;
            }
            points.push(p);
        }
    }
    if points.len() % 3 != 0 {
        return Err(format!(
            "ASCII STL: {} vertices, not whole triangles",
            points.len()
        ));
    }
    Ok(points)
}

/// `v` lines, kept where an `f` line uses them (1-based, negative: relative to the end).
fn obj_vertices(text: &str) -> Result<Vec<[f64; 3]>, String> {
    let mut all = Vec::new();
    let mut used = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        let mut t = line.split_ascii_whitespace();
        let at = |e: String| format!("line {}: {e}", n + 1);
        match t.next() {
            Some("v") => {
                let mut p = [0.0; 3];
                for c in &mut p {
                    *c = number(t.next().unwrap_or(""), "vertex").map_err(at)?;
                }
                all.push(p);
                used.push(false);
            }
            Some("f") => {
                for corner in t {
                    let i: i64 =
                        number(corner.split('/').next().unwrap_or(""), "face").map_err(at)?;
                    let index = if i < 0 { all.len() as i64 + i } else { i - 1 };
                    let slot = usize::try_from(index)
                        .ok()
                        .and_then(|k| used.get_mut(k))
                        .ok_or_else(|| at(format!("face uses vertex {i} of {}", all.len())))?;
                    *slot = true;
                }
            }
            _ => {}
        }
    }
    Ok(all
        .into_iter()
        .zip(used)
        .filter_map(|(p, u)| u.then_some(p))
        .collect())
}

/// An XML element: local name (namespace prefix dropped), attributes, children, text.
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<usize>,
    text: String,
}

/// A parsed document: every element in an arena, the root first, and the ids.
struct Doc {
    els: Vec<Element>,
    ids: HashMap<String, usize>,
}

impl Doc {
    fn parse(text: &str) -> Result<Doc, String> {
        use quick_xml::events::{BytesStart, Event};
        let mut reader = quick_xml::Reader::from_str(text);
        let mut els: Vec<Element> = Vec::new();
        let mut open: Vec<usize> = Vec::new();
        let start = |e: &BytesStart, els: &mut Vec<Element>, open: &[usize]| {
            let local = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
            let attrs = e
                .attributes()
                .map(|a| {
                    let a = a.map_err(|e| e.to_string())?;
                    let key = String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned();
                    Ok((key, a.unescape_value().map_err(|e| e.to_string())?.into()))
                })
                .collect::<Result<_, String>>()?;
            let i = els.len();
            els.push(Element {
                name: local,
                attrs,
                children: vec![],
                text: String::new(),
            });
            if let Some(&p) = open.last() {
                els[p].children.push(i);
            } else if i > 0 {
                return Err("more than one root element".to_string());
            }
            Ok::<usize, String>(i)
        };
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("XML at byte {}: {e}", reader.buffer_position()))?;
            match ev {
                Event::Start(e) => {
                    let i = start(&e, &mut els, &open)?;
                    open.push(i);
                }
                Event::Empty(e) => {
                    start(&e, &mut els, &open)?;
                }
                Event::End(_) => {
                    open.pop();
                }
                Event::Text(t) => {
                    if let Some(&i) = open.last() {
                        els[i]
                            .text
                            .push_str(&t.decode().map_err(|e| e.to_string())?);
                    }
                }
                Event::Eof => match open.last() {
                    None => break,
                    Some(&i) => return Err(format!("<{}> is not closed", els[i].name)),
                },
                _ => {}
            }
        }
        if els.is_empty() {
            return Err("no XML element".into());
        }
        let ids = els
            .iter()
            .enumerate()
            .filter_map(|(i, e)| Some((e.attr("id")?.to_string(), i)))
            .collect();
        Ok(Doc { els, ids })
    }

    fn children<'a>(&'a self, i: usize, name: &'a str) -> impl Iterator<Item = usize> + 'a {
        self.els[i]
            .children
            .iter()
            .copied()
            .filter(move |&c| self.els[c].name == name)
    }

    fn child(&self, i: usize, name: &str) -> Option<usize> {
        self.children(i, name).next()
    }

    /// The element a `#id` URL points at.
    fn target(&self, url: &str) -> Result<usize, String> {
        url.strip_prefix('#')
            .and_then(|id| self.ids.get(id).copied())
            .ok_or_else(|| format!("reference `{url}` names no element of this file"))
    }

    fn numbers<T: std::str::FromStr>(&self, i: usize) -> Result<Vec<T>, String> {
        let e = &self.els[i];
        e.text
            .split_ascii_whitespace()
            .map(|t| number(t, &format!("<{}>", e.name)))
            .collect()
    }
}

impl Element {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

/// Vertices of the instantiated visual scene (every geometry when the file has none), in
/// metres.
fn dae_vertices(text: &str) -> Result<Vec<[f64; 3]>, String> {
    let doc = Doc::parse(text)?;
    if doc.els[0].name != "COLLADA" {
        return Err(format!(
            "root element is <{}>, not <COLLADA>",
            doc.els[0].name
        ));
    }
    let unit = match doc
        .child(0, "asset")
        .and_then(|a| doc.child(a, "unit"))
        .and_then(|u| doc.els[u].attr("meter"))
    {
        Some(m) => number::<f64>(m, "<unit meter>")?,
        None => 1.0,
    };
    if !(unit.is_finite() && unit > 0.0) {
        return Err(format!("<unit meter=\"{unit}\"> must be positive"));
    }
    let scene = match doc
        .child(0, "scene")
        .and_then(|s| doc.child(s, "instance_visual_scene"))
    {
        Some(i) => Some(doc.target(doc.els[i].attr("url").unwrap_or(""))?),
        None => doc
            .child(0, "library_visual_scenes")
            .and_then(|l| doc.child(l, "visual_scene")),
    };
    let mut points = Vec::new();
    match scene {
        Some(s) => {
            for n in doc.children(s, "node") {
                visit_node(&doc, n, Matrix4::identity(), 0, &mut points)?;
            }
        }
        None => {
            for l in doc.children(0, "library_geometries") {
                for g in doc.children(l, "geometry") {
                    geometry_vertices(&doc, g, &Matrix4::identity(), &mut points)?;
                }
            }
        }
    }
    if points.is_empty() {
        return Err("no triangles in the scene".into());
    }
    Ok(points
        .into_iter()
        .map(|p: Point3<f64>| (p.coords * unit).into())
        .collect())
}

/// Nodes may instantiate library nodes; deeper than this is a reference cycle.
const MAX_NODE_DEPTH: usize = 64;

fn visit_node(
    doc: &Doc,
    node: usize,
    parent: Matrix4<f64>,
    depth: usize,
    out: &mut Vec<Point3<f64>>,
) -> Result<(), String> {
    if depth > MAX_NODE_DEPTH {
        return Err(format!(
            "nodes nested deeper than {MAX_NODE_DEPTH} (a cycle of instance_node?)"
        ));
    }
    let mut t = parent;
    for &c in &doc.els[node].children {
        let e = &doc.els[c];
        let v = || doc.numbers::<f64>(c);
        let need = |v: Vec<f64>, n: usize| {
            if v.len() == n && v.iter().all(|x| x.is_finite()) {
                Ok(v)
            } else {
                Err(format!("<{}> needs {n} finite numbers", e.name))
            }
        };
        match e.name.as_str() {
            "matrix" => t *= Matrix4::from_row_slice(&need(v()?, 16)?),
            "translate" => {
                let v = need(v()?, 3)?;
                t *= Matrix4::new_translation(&Vector3::new(v[0], v[1], v[2]));
            }
            "rotate" => {
                let v = need(v()?, 4)?;
                let axis = Unit::try_new(Vector3::new(v[0], v[1], v[2]), 1e-12)
                    .ok_or("<rotate> has a zero axis")?;
                t *= Rotation3::from_axis_angle(&axis, v[3].to_radians()).to_homogeneous();
            }
            "scale" => {
                let v = need(v()?, 3)?;
                t *= Matrix4::new_nonuniform_scaling(&Vector3::new(v[0], v[1], v[2]));
            }
            "lookat" | "skew" => {
                return Err(format!("node transform <{}> is not supported", e.name))
            }
            _ => {}
        }
    }
    for &c in &doc.els[node].children {
        let url = || doc.target(doc.els[c].attr("url").unwrap_or(""));
        match doc.els[c].name.as_str() {
            "node" => visit_node(doc, c, t, depth + 1, out)?,
            "instance_node" => visit_node(doc, url()?, t, depth + 1, out)?,
            "instance_geometry" => geometry_vertices(doc, url()?, &t, out)?,
            "instance_controller" => {
                return Err("skinned geometry (instance_controller) is not supported".into())
            }
            _ => {}
        }
    }
    Ok(())
}

/// The surface primitives of a `<geometry>`: their `<p>` lists index the vertices through the
/// VERTEX input's offset.
const SURFACES: [&str; 5] = ["triangles", "polylist", "polygons", "tristrips", "trifans"];

fn geometry_vertices(
    doc: &Doc,
    geometry: usize,
    t: &Matrix4<f64>,
    out: &mut Vec<Point3<f64>>,
) -> Result<(), String> {
    let g = &doc.els[geometry];
    let id = g.attr("id").unwrap_or("?");
    let at = |e: String| format!("geometry `{id}`: {e}");
    let mesh = doc
        .child(geometry, "mesh")
        .ok_or_else(|| at("no <mesh> (other geometry kinds are not supported)".into()))?;
    for prim in SURFACES.iter().flat_map(|s| doc.children(mesh, s)) {
        let inputs: Vec<&Element> = doc.children(prim, "input").map(|i| &doc.els[i]).collect();
        let offset = |e: &Element| number::<usize>(e.attr("offset").unwrap_or("0"), "offset");
        let mut stride = 1;
        for i in &inputs {
            stride = stride.max(offset(i).map_err(at)? + 1);
        }
        let vin = inputs
            .iter()
            .find(|i| i.attr("semantic") == Some("VERTEX"))
            .ok_or_else(|| at(format!("<{}> has no VERTEX input", doc.els[prim].name)))?;
        let voff = offset(vin).map_err(at)?;
        let positions = positions(
            doc,
            doc.target(vin.attr("source").unwrap_or("")).map_err(at)?,
        )
        .map_err(at)?;
        let lists = doc.children(prim, "p").chain(
            doc.children(prim, "ph")
                .flat_map(|ph| doc.children(ph, "p").collect::<Vec<_>>()),
        );
        let mut used = vec![false; positions.len()];
        for p in lists {
            let idx = doc.numbers::<usize>(p).map_err(at)?;
            for k in idx.iter().skip(voff).step_by(stride) {
                *used
                    .get_mut(*k)
                    .ok_or_else(|| at(format!("index {k} past {} positions", positions.len())))? =
                    true;
            }
        }
        out.extend(
            positions
                .iter()
                .zip(used)
                .filter(|&(_, u)| u)
                .map(|(p, _)| t.transform_point(p)),
        );
    }
    Ok(())
}

/// The POSITION source of a `<vertices>` element, read through its accessor.
fn positions(doc: &Doc, vertices: usize) -> Result<Vec<Point3<f64>>, String> {
    let input = doc
        .children(vertices, "input")
        .find(|&i| doc.els[i].attr("semantic") == Some("POSITION"))
        .ok_or("<vertices> has no POSITION input")?;
    let source = doc.target(doc.els[input].attr("source").unwrap_or(""))?;
    let arr = doc
        .child(source, "float_array")
        .ok_or("position source has no <float_array>")?;
    let values = doc.numbers::<f64>(arr)?;
    let acc = doc
        .child(source, "technique_common")
        .and_then(|t| doc.child(t, "accessor"))
        .ok_or("position source has no accessor")?;
    let a = &doc.els[acc];
    let field = |k: &str, default: &str| number::<usize>(a.attr(k).unwrap_or(default), k);
    let (count, stride, offset) = (
        field("count", "0")?,
        field("stride", "1")?,
        field("offset", "0")?,
    );
    if stride < 3 || (count > 0 && offset + (count - 1) * stride + 3 > values.len()) {
        return Err(format!(
            "accessor of {count} x stride {stride} from {offset} does not fit {} values",
            values.len()
        ));
    }
    Ok((0..count)
        .map(|i| {
            let b = offset + i * stride;
            Point3::new(values[b], values[b + 1], values[b + 2])
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary_stl(tris: &[[[f32; 3]; 3]]) -> Vec<u8> {
        let mut b = vec![0u8; 80];
        b.extend((tris.len() as u32).to_le_bytes());
        for t in tris {
            b.extend([0u8; 12]);
            for v in t {
                for c in v {
                    b.extend(c.to_le_bytes());
                }
            }
            b.extend([0u8; 2]);
        }
        b
    }

    #[test]
    fn stl_binary_and_ascii() {
        let tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.5]];
        let mut b = binary_stl(&[tri]);
        // A binary header may start with "solid" too.
        b[..5].copy_from_slice(b"solid");
        assert_eq!(stl_vertices(&b).unwrap()[2], [0.0, 2.0, 0.5]);
        let e = stl_vertices(&b[..b.len() - 1]).unwrap_err();
        assert!(e.contains("needs 134 bytes"), "{e}");
        let ascii = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 2 5e-1\n  endloop\n endfacet\nendsolid t\n";
        assert_eq!(stl_vertices(ascii.as_bytes()).unwrap()[2], [0.0, 2.0, 0.5]);
        let e = stl_vertices(b"solid t\n vertex 0 zero 0\n").unwrap_err();
        assert!(e.contains("`zero`"), "{e}");
    }

    #[test]
    fn obj_keeps_the_vertices_faces_use() {
        let obj = "# t\nv 0 0 0\nv 1 0 0\nv 9 9 9\nv 0 1 0 1.0\nf 1/1/1 2//2 -1\n";
        assert_eq!(
            obj_vertices(obj).unwrap(),
            vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
        );
        assert!(obj_vertices("v 0 0 0\nf 1 2 3\n")
            .unwrap_err()
            .contains("line 2"));
    }

    #[test]
    fn collada_nodes_units_and_indices() {
        // Two instances of one triangle list: one moved by a matrix, one by translate+rotate
        // inside a library node; a stray position that no <p> uses; centimetres.
        let dae = r##"<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
 <library_geometries><geometry id="g"><mesh>
  <source id="pos"><float_array id="pa" count="12">0 0 0 100 0 0 0 100 0 7 7 7</float_array>
   <technique_common><accessor source="#pa" count="4" stride="3">
    <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
   </accessor></technique_common></source>
  <source id="nrm"><float_array id="na" count="3">0 0 1</float_array></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <polylist count="1"><input semantic="NORMAL" source="#nrm" offset="0"/>
   <input semantic="VERTEX" source="#v" offset="1"/><vcount>3</vcount><p>0 0 0 1 0 2</p></polylist>
 </mesh></geometry></library_geometries>
 <library_nodes><node id="ln"><translate>0 0 50</translate><rotate>0 0 1 90</rotate>
  <instance_geometry url="#g"/></node></library_nodes>
 <library_visual_scenes><visual_scene id="s">
  <node><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#g"/></node>
  <node><instance_node url="#ln"/></node>
 </visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>"##;
        let v = dae_vertices(dae).unwrap();
        assert_eq!(v.len(), 6, "{v:?}");
        let near = |a: [f64; 3], b: [f64; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-12);
        assert!(near(v[0], [0.1, 0.0, 0.0]) && near(v[1], [1.1, 0.0, 0.0]));
        // Rotated 90 degrees about z, then lifted 0.5 m: (1, 0, 0) -> (0, 1, 0.5).
        assert!(near(v[4], [0.0, 1.0, 0.5]), "{:?}", v[4]);
        assert!(!v.iter().any(|p| near(*p, [0.07; 3])));
        let broken = dae.replace("0 0 0 1 0 2", "0 0 0 1 0 9");
        assert!(dae_vertices(&broken).unwrap_err().contains("index 9"));
        let cyclic = dae.replace(
            "<instance_geometry url=\"#g\"/></node></library_nodes>",
            "<instance_node url=\"#ln\"/></node></library_nodes>",
        );
        assert!(dae_vertices(&cyclic).unwrap_err().contains("cycle"));
        assert!(dae_vertices("<COLLADA><unclosed></COLLADA>").is_err());
    }
}
