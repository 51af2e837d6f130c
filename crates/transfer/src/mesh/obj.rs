//! Wavefront OBJ reader: `v x y z [r g b]`, `vn`, `f` with `v`, `v/vt`,
//! `v//vn`, `v/vt/vn` corners and negative (relative) indices. The vertices
//! are the `v` records in file order. Normals referenced by faces are
//! averaged per position (OBJ normals belong to face corners). Groups,
//! materials and texture coordinates are ignored.

use probelight_sh::linalg::try_normalize;

use super::{push_polygon, Mesh, MeshErrorKind};

pub(super) fn parse(bytes: &[u8]) -> Result<Mesh, MeshErrorKind> {
    let text = std::str::from_utf8(bytes).map_err(|_| MeshErrorKind::Syntax("OBJ file is not UTF-8 text".into()))?;
    let mut mesh = Mesh::default();
    let mut colors: Vec<[f32; 3]> = Vec::new();
    let mut vn: Vec<[f64; 3]> = Vec::new();
    // (position, normal) pairs referenced by faces
    let mut corner_normals: Vec<(usize, usize)> = Vec::new();
    let mut all_have_normals = true;
    let mut face = 0usize;
    let mut poly: Vec<i64> = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let err = |m: String| MeshErrorKind::Syntax(format!("line {}: {m}", ln + 1));
        let mut w = line.split_ascii_whitespace();
        let nums = |w: std::str::SplitAsciiWhitespace| -> Result<Vec<f64>, MeshErrorKind> {
            w.map(|t| t.parse::<f64>().map_err(|_| err(format!("'{t}' is not a number")))).collect()
        };
        match w.next() {
            Some("v") => {
                let v = nums(w)?;
                if v.len() < 3 {
                    return Err(err("'v' needs 3 coordinates".into()));
                }
                mesh.positions.push([v[0] as f32, v[1] as f32, v[2] as f32]);
                if v.len() >= 6 {
                    colors.push([v[3] as f32, v[4] as f32, v[5] as f32]);
                }
            }
            Some("vn") => {
                let v = nums(w)?;
                if v.len() < 3 {
                    return Err(err("'vn' needs 3 components".into()));
                }
                vn.push([v[0], v[1], v[2]]);
            }
            Some("f") => {
                poly.clear();
                let nv = mesh.positions.len() as i64;
                for corner in w {
                    let mut parts = corner.split('/');
                    let resolve = |s: &str, n: i64| -> Result<i64, MeshErrorKind> {
                        let i: i64 = s.parse().map_err(|_| err(format!("bad face index '{corner}'")))?;
                        // 1-based; negative counts back from the last one read
                        Ok(if i < 0 { n + i } else { i - 1 })
                    };
                    let p = resolve(parts.next().unwrap_or(""), nv)?;
                    poly.push(p);
                    match parts.nth(1) {
                        Some(s) if !s.is_empty() => {
                            let n = resolve(s, vn.len() as i64)?;
                            if n < 0 || n as usize >= vn.len() {
                                return Err(err(format!("normal index in '{corner}' out of range")));
                            }
                            if p >= 0 {
                                corner_normals.push((p as usize, n as usize));
                            }
                        }
                        _ => all_have_normals = false,
                    }
                }
                push_polygon(&mut mesh.triangles, face, &poly, mesh.positions.len())?;
                face += 1;
            }
            _ => {}
        }
    }
    if !colors.is_empty() {
        if colors.len() != mesh.positions.len() {
            return Err(MeshErrorKind::Syntax(format!("{} of {} 'v' records carry colours", colors.len(), mesh.positions.len())));
        }
        mesh.colors = Some(colors);
    }
    if all_have_normals && !corner_normals.is_empty() {
        let mut acc = vec![[0.0f64; 3]; mesh.positions.len()];
        let mut seen = vec![false; mesh.positions.len()];
        for (p, n) in corner_normals {
            let u = try_normalize(vn[n]).unwrap_or([0.0; 3]);
            for c in 0..3 {
                acc[p][c] += u[c];
            }
            seen[p] = true;
        }
        // positions no face uses have no normal: compute all instead
        if seen.iter().all(|&s| s) {
            mesh.normals = Some(acc.into_iter().map(|a| try_normalize(a).map_or([0.0, 1.0, 0.0], |n| n.map(|c| c as f32))).collect());
        }
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quads_negative_indices_normals_and_colours() {
        let t = "# quad\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nv 0 1 0 1 1 1\nvn 0 0 2\n\
                 f -4//1 -3//1 -2//1 -1//1\n";
        let m = parse(t.as_bytes()).unwrap();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(m.normals.unwrap()[3], [0.0, 0.0, 1.0]);
        assert_eq!(m.colors.unwrap()[1], [0.0, 1.0, 0.0]);
    }

    #[test]
    fn out_of_range_and_syntax_errors() {
        let e = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap_err();
        assert!(matches!(e, MeshErrorKind::IndexOutOfRange { index: 3, vertices: 3, .. }), "{e}");
        let e = parse(b"v 0 zero 0\n").unwrap_err();
        assert!(e.to_string().contains("line 1"), "{e}");
        let e = parse(b"v 0 0 0\nv 1 0 0\nf 1 2\n").unwrap_err();
        assert!(matches!(e, MeshErrorKind::DegenerateFace { count: 2, .. }), "{e}");
    }
}
