//! PLY reader (Turk 1994; the Stanford scans): `ascii`, `binary_little_endian`
//! and `binary_big_endian` 1.0. Reads `vertex` (`x y z`, optional `nx ny nz`,
//! optional `red green blue`; any other property is skipped) and `face`
//! (`vertex_indices` or `vertex_index` list); other elements are skipped.

use super::{check_count, push_polygon, srgb_to_linear, Mesh, MeshErrorKind, MeshLimits};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Scalar> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug)]
struct Property {
    name: String,
    /// `Some(count type)` for list properties.
    list: Option<Scalar>,
    ty: Scalar,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

#[derive(Clone, Copy, PartialEq)]
enum Format {
    Ascii,
    Le,
    Be,
}

fn syntax(msg: impl Into<String>) -> MeshErrorKind {
    MeshErrorKind::Syntax(msg.into())
}

/// Source of property values: ASCII tokens or binary bytes.
trait Values {
    fn next(&mut self, ty: Scalar, what: &str) -> Result<f64, MeshErrorKind>;
}

struct Ascii<'a> {
    tokens: std::str::SplitAsciiWhitespace<'a>,
}
impl Values for Ascii<'_> {
    fn next(&mut self, _ty: Scalar, what: &str) -> Result<f64, MeshErrorKind> {
        let t = self.tokens.next().ok_or_else(|| MeshErrorKind::Truncated(format!("file ends in {what}")))?;
        t.parse::<f64>().map_err(|_| syntax(format!("{what}: '{t}' is not a number")))
    }
}

struct Binary<'a> {
    data: &'a [u8],
    pos: usize,
    big: bool,
}
impl Values for Binary<'_> {
    fn next(&mut self, ty: Scalar, what: &str) -> Result<f64, MeshErrorKind> {
        let n = ty.size();
        let Some(b) = self.data.get(self.pos..self.pos + n) else {
            return Err(MeshErrorKind::Truncated(format!(
                "file ends in {what} (byte {} of the body, {} bytes present)",
                self.pos,
                self.data.len()
            )));
        };
        self.pos += n;
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b);
        if self.big {
            a[..n].reverse();
        }
        Ok(match ty {
            Scalar::I8 => a[0] as i8 as f64,
            Scalar::U8 => a[0] as f64,
            Scalar::I16 => i16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(a),
        })
    }
}

/// Parses a whole PLY file.
pub(super) fn parse(bytes: &[u8], limits: &MeshLimits) -> Result<Mesh, MeshErrorKind> {
    // the header is ASCII and ends with a line "end_header"
    let marker = b"end_header";
    let end = bytes.windows(marker.len()).position(|w| w == marker).ok_or_else(|| syntax("no 'end_header' line: not a PLY file"))?;
    let mut body = end + marker.len();
    while body < bytes.len() && bytes[body] == b'\r' {
        body += 1;
    }
    if body < bytes.len() && bytes[body] == b'\n' {
        body += 1;
    }
    let header = std::str::from_utf8(&bytes[..end]).map_err(|_| syntax("header is not text"))?;
    let mut lines = header.lines();
    if lines.next().map(str::trim) != Some("ply") {
        return Err(syntax("first line is not 'ply'"));
    }
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    for line in lines {
        let w: Vec<&str> = line.split_ascii_whitespace().collect();
        match w.as_slice() {
            [] | ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => {
                format = Some(match *f {
                    "ascii" => Format::Ascii,
                    "binary_little_endian" => Format::Le,
                    "binary_big_endian" => Format::Be,
                    other => return Err(syntax(format!("unknown PLY format '{other}'"))),
                })
            }
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count.parse().map_err(|_| syntax(format!("bad element count '{count}'")))?,
                props: Vec::new(),
            }),
            ["property", "list", ct, it, name] => {
                let e = elements.last_mut().ok_or_else(|| syntax("property before any element"))?;
                let (Some(c), Some(i)) = (Scalar::parse(ct), Scalar::parse(it)) else {
                    return Err(syntax(format!("unknown list types '{ct} {it}'")));
                };
                e.props.push(Property { name: name.to_string(), list: Some(c), ty: i });
            }
            ["property", ty, name] => {
                let e = elements.last_mut().ok_or_else(|| syntax("property before any element"))?;
                let t = Scalar::parse(ty).ok_or_else(|| syntax(format!("unknown property type '{ty}'")))?;
                e.props.push(Property { name: name.to_string(), list: None, ty: t });
            }
            _ => return Err(syntax(format!("unexpected header line '{line}'"))),
        }
    }
    let format = format.ok_or_else(|| syntax("no 'format' line"))?;
    let data = &bytes[body..];
    check_counts(&elements, format, data.len(), limits)?;
    match format {
        Format::Ascii => {
            let text = std::str::from_utf8(data).map_err(|_| syntax("ASCII body is not text"))?;
            read_body(&elements, &mut Ascii { tokens: text.split_ascii_whitespace() })
        }
        Format::Le | Format::Be => read_body(&elements, &mut Binary { data, pos: 0, big: format == Format::Be }),
    }
}

/// Refuses element counts the body cannot hold, before anything is
/// allocated: every element needs at least its fixed-size properties'
/// bytes (a list at least its count) in a binary body, and at least one
/// character and one separator per property in an ASCII one; and the
/// vertex and face counts must be within `limits`.
fn check_counts(elements: &[Element], format: Format, body: usize, limits: &MeshLimits) -> Result<(), MeshErrorKind> {
    let mut need = 0u128;
    for e in elements {
        let per: u128 = match format {
            Format::Ascii => 2 * e.props.len() as u128,
            _ => e.props.iter().map(|p| p.list.unwrap_or(p.ty).size() as u128).sum(),
        };
        need += per * e.count as u128;
        if per == 0 && e.count > body {
            return Err(syntax(format!("element '{}' declares {} entries with no properties", e.name, e.count)));
        }
        match e.name.as_str() {
            "vertex" => check_count("vertices", e.count, limits.max_vertices)?,
            "face" => check_count("faces", e.count, limits.max_triangles)?,
            _ => {}
        }
    }
    // (an ASCII body may lack the separator after its last value)
    if need > body as u128 + 1 {
        let counts: Vec<String> = elements.iter().map(|e| format!("{} {}", e.count, e.name)).collect();
        return Err(MeshErrorKind::Truncated(format!(
            "the header declares {} (at least {need} bytes), the body has {body}",
            counts.join(", ")
        )));
    }
    Ok(())
}

fn read_body(elements: &[Element], src: &mut dyn Values) -> Result<Mesh, MeshErrorKind> {
    let mut mesh = Mesh::default();
    let mut vertex_count = 0usize;
    for e in elements {
        let idx = |n: &str| e.props.iter().position(|p| p.name == n && p.list.is_none());
        match e.name.as_str() {
            "vertex" => {
                vertex_count = e.count;
                let xyz = [idx("x"), idx("y"), idx("z")];
                let [Some(ix), Some(iy), Some(iz)] = xyz else {
                    return Err(syntax("vertex element lacks x, y or z"));
                };
                let nrm = [idx("nx"), idx("ny"), idx("nz")];
                let col = [idx("red"), idx("green"), idx("blue")];
                let has_n = nrm.iter().all(Option::is_some);
                let has_c = col.iter().all(Option::is_some);
                mesh.positions.reserve(e.count);
                let mut normals = Vec::with_capacity(if has_n { e.count } else { 0 });
                let mut colors = Vec::with_capacity(if has_c { e.count } else { 0 });
                let mut vals = vec![0.0f64; e.props.len()];
                for v in 0..e.count {
                    for (k, p) in e.props.iter().enumerate() {
                        vals[k] = read_prop(p, src, &format!("vertex {v}"))?;
                    }
                    mesh.positions.push([vals[ix] as f32, vals[iy] as f32, vals[iz] as f32]);
                    if has_n {
                        normals.push(nrm.map(|i| vals[i.unwrap()] as f32));
                    }
                    if has_c {
                        colors.push(col.map(|i| {
                            let i = i.unwrap();
                            match e.props[i].ty {
                                Scalar::U8 => srgb_to_linear(vals[i] as f32 / 255.0),
                                Scalar::U16 => srgb_to_linear(vals[i] as f32 / 65535.0),
                                _ => vals[i] as f32,
                            }
                        }));
                    }
                }
                mesh.normals = has_n.then_some(normals);
                mesh.colors = has_c.then_some(colors);
            }
            "face" => {
                let li = e
                    .props
                    .iter()
                    .position(|p| p.list.is_some() && (p.name == "vertex_indices" || p.name == "vertex_index"))
                    .ok_or_else(|| syntax("face element lacks a vertex_indices list"))?;
                let mut poly = Vec::with_capacity(4);
                for f in 0..e.count {
                    for (k, p) in e.props.iter().enumerate() {
                        let what = format!("face {f}");
                        if k == li {
                            let n = src.next(p.list.unwrap(), &what)?;
                            if !(0.0..=1e6).contains(&n) {
                                return Err(syntax(format!("{what}: vertex count {n}")));
                            }
                            poly.clear();
                            for _ in 0..n as usize {
                                poly.push(src.next(p.ty, &what)? as i64);
                            }
                        } else {
                            read_prop(p, src, &what)?;
                        }
                    }
                    push_polygon(&mut mesh.triangles, f, &poly, vertex_count)?;
                }
            }
            _ => {
                for r in 0..e.count {
                    for p in &e.props {
                        read_prop(p, src, &format!("{} {r}", e.name))?;
                    }
                }
            }
        }
    }
    Ok(mesh)
}

/// Reads one property (a list's values are read and dropped; its count is returned).
fn read_prop(p: &Property, src: &mut dyn Values, what: &str) -> Result<f64, MeshErrorKind> {
    match p.list {
        None => src.next(p.ty, what),
        Some(ct) => {
            let n = src.next(ct, what)?;
            if !(0.0..=1e6).contains(&n) {
                return Err(syntax(format!("{what}: list length {n}")));
            }
            for _ in 0..n as usize {
                src.next(p.ty, what)?;
            }
            Ok(n)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary(big: bool) -> Vec<u8> {
        let fmt = if big { "binary_big_endian" } else { "binary_little_endian" };
        let mut b = format!(
            "ply\nformat {fmt} 1.0\ncomment test\nelement vertex 4\nproperty float x\nproperty float y\n\
             property float z\nproperty float confidence\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n\
             element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        )
        .into_bytes();
        let f = |b: &mut Vec<u8>, x: f32| b.extend(if big { x.to_be_bytes() } else { x.to_le_bytes() });
        for (i, p) in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]].iter().enumerate() {
            for &c in p {
                f(&mut b, c);
            }
            f(&mut b, 0.5);
            b.extend([255u8, 0, i as u8 * 60]);
        }
        b.push(4);
        for i in [0i32, 1, 2, 3] {
            b.extend(if big { i.to_be_bytes() } else { i.to_le_bytes() });
        }
        b
    }

    #[test]
    fn both_endiannesses_and_quads() {
        for big in [false, true] {
            let m = parse(&binary(big), &MeshLimits::default()).unwrap();
            assert_eq!(m.positions[2], [1.0, 1.0, 0.0]);
            assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
            let c = m.colors.unwrap();
            assert_eq!(c[0], [1.0, 0.0, 0.0]);
            assert!((c[1][2] - srgb_to_linear(60.0 / 255.0)).abs() < 1e-7);
        }
    }

    #[test]
    fn truncated_binary_is_an_error() {
        let b = binary(false);
        let e = parse(&b[..b.len() - 3], &MeshLimits::default()).unwrap_err();
        assert!(matches!(e, MeshErrorKind::Truncated(_)), "{e}");
        assert!(e.to_string().contains("face 0"), "{e}");
    }

    #[test]
    fn ascii_with_extra_properties() {
        let t = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                 property float intensity\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
                 0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n";
        let m = parse(t.as_bytes(), &MeshLimits::default()).unwrap();
        assert_eq!(m.positions.len(), 3);
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        let bad = t.replace("3 0 1 2", "3 0 1 7");
        assert!(matches!(parse(bad.as_bytes(), &MeshLimits::default()), Err(MeshErrorKind::IndexOutOfRange { index: 7, .. })));
    }
}
