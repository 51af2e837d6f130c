//! glTF 2.0 reader (`.gltf` with external or `data:` buffers, `.glb`).
//!
//! Walks the default scene (else the first; else every root node) depth
//! first, applying each node's world transform (positions by the matrix,
//! normals by its inverse transpose; a mirroring transform flips the
//! winding). Every triangle primitive (`TRIANGLES`, `TRIANGLE_STRIP`,
//! `TRIANGLE_FAN`) of every mesh instance is appended in that order, so a
//! mesh used by two nodes appears twice. `POINTS`/`LINES` primitives are
//! skipped. Vertex order within a primitive is the accessor order.

use std::path::Path;

use base64::Engine as _;
use gltf::mesh::Mode;

use super::{Mesh, MeshErrorKind};

fn syntax(m: impl Into<String>) -> MeshErrorKind {
    MeshErrorKind::Syntax(m.into())
}

type Mat4 = [[f32; 4]; 4]; // column-major, as glTF stores it

fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut r = [[0.0f32; 4]; 4];
    for (c, col) in r.iter_mut().enumerate() {
        for (row, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][row] * b[c][k]).sum();
        }
    }
    r
}

pub(super) fn parse(bytes: &[u8], dir: &Path) -> Result<Mesh, MeshErrorKind> {
    let doc = gltf::Gltf::from_slice(bytes).map_err(|e| syntax(format!("glTF: {e}")))?;
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    for b in doc.buffers() {
        let data = match b.source() {
            gltf::buffer::Source::Bin => doc.blob.clone().ok_or_else(|| syntax("buffer refers to a GLB chunk that is absent"))?,
            gltf::buffer::Source::Uri(uri) => {
                if let Some(rest) = uri.strip_prefix("data:") {
                    let b64 = rest.split_once(";base64,").map(|x| x.1).ok_or_else(|| syntax("data URI is not base64"))?;
                    base64::engine::general_purpose::STANDARD.decode(b64).map_err(|e| syntax(format!("buffer data URI: {e}")))?
                } else {
                    let p = dir.join(uri);
                    std::fs::read(&p).map_err(|e| syntax(format!("buffer \"{}\": {e}", p.display())))?
                }
            }
        };
        if data.len() < b.length() {
            return Err(MeshErrorKind::Truncated(format!("buffer {} holds {} bytes, declares {}", b.index(), data.len(), b.length())));
        }
        buffers.push(data);
    }
    let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(s) => s.nodes().collect(),
        None => {
            let mut is_child = vec![false; doc.nodes().len()];
            for n in doc.nodes() {
                for c in n.children() {
                    is_child[c.index()] = true;
                }
            }
            doc.nodes().filter(|n| !is_child[n.index()]).collect()
        }
    };
    let identity: Mat4 = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let mut mesh = Mesh { normals: Some(Vec::new()), colors: Some(Vec::new()), ..Default::default() };
    let mut any_normals = false;
    let mut any_colors = false;
    let mut stack: Vec<(gltf::Node, Mat4, usize)> = roots.into_iter().rev().map(|n| (n, identity, 0)).collect();
    while let Some((node, parent, depth)) = stack.pop() {
        if depth > 256 {
            return Err(syntax("node hierarchy deeper than 256 (a cycle?)"));
        }
        let world = mul(&parent, &node.transform().matrix());
        if let Some(m) = node.mesh() {
            for prim in m.primitives() {
                let (n, c) = append_primitive(&mut mesh, &prim, &world, &buffers)?;
                any_normals |= n;
                any_colors |= c;
            }
        }
        let children: Vec<_> = node.children().collect();
        for c in children.into_iter().rev() {
            stack.push((c, world, depth + 1));
        }
    }
    if !any_normals {
        mesh.normals = None;
    }
    if !any_colors {
        mesh.colors = None;
    }
    Ok(mesh)
}

/// Appends one primitive; returns whether it had normals and colours.
fn append_primitive(mesh: &mut Mesh, prim: &gltf::Primitive, m: &Mat4, buffers: &[Vec<u8>]) -> Result<(bool, bool), MeshErrorKind> {
    if !matches!(prim.mode(), Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan) {
        return Ok((false, false));
    }
    let reader = prim.reader(|b| buffers.get(b.index()).map(|v| v.as_slice()));
    let pos: Vec<[f32; 3]> = reader.read_positions().ok_or_else(|| syntax("a triangle primitive has no POSITION"))?.collect();
    let base = mesh.positions.len() as u32;
    let n = pos.len();
    mesh.positions.extend(pos.iter().map(|p| {
        let mut r = [0.0f32; 3];
        for (row, v) in r.iter_mut().enumerate() {
            *v = m[0][row] * p[0] + m[1][row] * p[1] + m[2][row] * p[2] + m[3][row];
        }
        r
    }));
    // normal matrix: cofactor matrix of the upper 3x3 (inverse transpose up to scale)
    let a = |r: usize, c: usize| m[c][r] as f64;
    let cof = |r: usize, c: usize| {
        let (r1, r2, c1, c2) = ((r + 1) % 3, (r + 2) % 3, (c + 1) % 3, (c + 2) % 3);
        a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1)
    };
    let det: f64 = (0..3).map(|c| a(0, c) * cof(0, c)).sum();
    let normals: Option<Vec<[f32; 3]>> = reader.read_normals().map(|it| it.collect());
    let had_normals = normals.is_some();
    let out_n = mesh.normals.as_mut().unwrap();
    match normals {
        Some(ns) if ns.len() == n => out_n.extend(ns.iter().map(|v| {
            let mut r = [0.0f64; 3];
            for (row, x) in r.iter_mut().enumerate() {
                *x = (0..3).map(|c| cof(row, c) * v[c] as f64).sum::<f64>() * det.signum();
            }
            probelight_sh::linalg::try_normalize(r).map_or([0.0, 1.0, 0.0], |u| u.map(|x| x as f32))
        })),
        Some(_) => return Err(syntax("NORMAL and POSITION counts differ")),
        None => out_n.extend(std::iter::repeat_n([f32::NAN; 3], n)),
    }
    let colors: Option<Vec<[f32; 3]>> = reader.read_colors(0).map(|c| c.into_rgb_f32().collect());
    let had_colors = colors.is_some();
    let out_c = mesh.colors.as_mut().unwrap();
    match colors {
        Some(cs) if cs.len() == n => out_c.extend(cs),
        Some(_) => return Err(syntax("COLOR_0 and POSITION counts differ")),
        None => out_c.extend(std::iter::repeat_n([1.0f32; 3], n)),
    }
    let idx: Vec<u32> = match reader.read_indices() {
        Some(i) => i.into_u32().collect(),
        None => (0..n as u32).collect(),
    };
    if let Some(&bad) = idx.iter().find(|&&i| i as usize >= n) {
        return Err(MeshErrorKind::IndexOutOfRange { face: mesh.triangles.len(), index: bad as i64, vertices: n });
    }
    let flip = det < 0.0;
    let mut push = |t: [u32; 3]| {
        let t = if flip { [t[0], t[2], t[1]] } else { t };
        mesh.triangles.push(t.map(|i| i + base));
    };
    match prim.mode() {
        Mode::Triangles => idx.chunks_exact(3).for_each(|c| push([c[0], c[1], c[2]])),
        Mode::TriangleStrip => (2..idx.len()).for_each(|k| {
            if k % 2 == 0 {
                push([idx[k - 2], idx[k - 1], idx[k]])
            } else {
                push([idx[k - 1], idx[k - 2], idx[k]])
            }
        }),
        _ => (2..idx.len()).for_each(|k| push([idx[0], idx[k - 1], idx[k]])),
    }
    Ok((had_normals, had_colors))
}
