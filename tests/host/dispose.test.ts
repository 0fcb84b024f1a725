// dispose frees every geometry, material and texture of a graph (each fires its 'dispose' event).
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { disposeObjectTree } from '../../src/host/dispose';

describe('disposeObjectTree', () => {
  it('disposes geometries, materials (also arrays), their maps, uniform textures and the background', () => {
    const disposed: string[] = [];
    const track = <T extends { addEventListener(t: 'dispose', f: () => void): void }>(
      name: string,
      x: T,
    ): T => {
      x.addEventListener('dispose', () => disposed.push(name));
      return x;
    };
    const scene = new THREE.Scene();
    scene.background = track('background', new THREE.DataTexture(new Uint8Array(4), 1, 1));
    const map = track('map', new THREE.DataTexture(new Uint8Array(4), 1, 1));
    const uniformTexture = track('uniform', new THREE.DataTexture(new Uint8Array(4), 1, 1));
    const group = new THREE.Group();
    group.add(
      new THREE.Mesh(
        track('g1', new THREE.BoxGeometry()),
        track('m1', new THREE.MeshBasicMaterial({ map })),
      ),
    );
    group.add(
      new THREE.Mesh(track('g2', new THREE.BoxGeometry()), [
        track('m2', new THREE.MeshBasicMaterial()),
        track('m3', new THREE.ShaderMaterial({ uniforms: { t: { value: uniformTexture } } })),
      ]),
    );
    scene.add(group);
    disposeObjectTree(scene);
    expect(disposed.sort()).toEqual(['background', 'g1', 'g2', 'm1', 'm2', 'm3', 'map', 'uniform']);
  });
});
