#!/usr/bin/env python3
"""Writes bounder's visual meshes: torso.dae (COLLADA, a 1.0 x 0.26 x 0.1 m box), thigh.stl and
shin.stl (ASCII STL cylinders along z, centred: radius 0.035 / 0.03 m, length 0.24 m). Visuals
only (RViz); the URDF's collisions are primitives, so the physics does not depend on them."""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def box_dae(path, sx, sy, sz):
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    v = [(x, y, z) for z in (-hz, hz) for y in (-hy, hy) for x in (-hx, hx)]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    pos = ' '.join('%g %g %g' % p for p in v)
    idx = ' '.join('%d %d %d' % f for f in faces)
    text = f'''<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="torso" name="torso">
      <mesh>
        <source id="torso-positions">
          <float_array id="torso-positions-array" count="{3 * len(v)}">{pos}</float_array>
          <technique_common>
            <accessor source="#torso-positions-array" count="{len(v)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="torso-vertices"><input semantic="POSITION" source="#torso-positions"/></vertices>
        <triangles count="{len(faces)}">
          <input semantic="VERTEX" source="#torso-vertices" offset="0"/>
          <p>{idx}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="torso-node"><instance_geometry url="#torso"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
'''
    with open(path, 'w') as f:
        f.write(text)


def cylinder_stl(path, name, r, length, n=16):
    h = length / 2
    ring = [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n)) for k in range(n)]
    tris = []
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        tris += [((x0, y0, -h), (x1, y1, -h), (x1, y1, h)), ((x0, y0, -h), (x1, y1, h), (x0, y0, h)),
                 ((0, 0, h), (x0, y0, h), (x1, y1, h)), ((0, 0, -h), (x1, y1, -h), (x0, y0, -h))]
    lines = ['solid ' + name]
    for t in tris:
        lines += ['  facet normal 0 0 0', '    outer loop'] + ['      vertex %g %g %g' % p for p in t] + \
                 ['    endloop', '  endfacet']
    lines.append('endsolid ' + name)
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    box_dae(os.path.join(HERE, 'torso.dae'), 1.0, 0.26, 0.1)
    cylinder_stl(os.path.join(HERE, 'thigh.stl'), 'thigh', 0.035, 0.24)
    cylinder_stl(os.path.join(HERE, 'shin.stl'), 'shin', 0.03, 0.24)
