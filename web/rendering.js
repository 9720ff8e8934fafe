// smap demo: the three.js drawing shared by the page's views (web/app.js: the map's source and
// target; web/signature_view.js: the surface curves are picked on). Nothing here computes
// geometry the library decides; it turns positions and triangles into what WebGL draws.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// A canvas with its renderer, camera, orbit controls and lights; show() puts a mesh in it and
// frames it, setOverlay() draws a group over it (one per slot: 'overlay' the loops, 'curves' the
// feature curves being edited).
export class View {
    constructor(canvas) {
        this.canvas = canvas;
        // preserveDrawingBuffer: the canvas can be read back (tests, screenshots).
        this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
        this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
        this.renderer.setClearColor(0xffffff);
        this.scene = new THREE.Scene();
        this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
        this.camera.position.set(0, 0, 4);
        this.controls = new OrbitControls(this.camera, canvas);
        this.controls.enableDamping = true;
        this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
        const key = new THREE.DirectionalLight(0xffffff, 1.6);
        key.position.set(1, 1.5, 2);
        this.camera.add(key);
        this.scene.add(this.camera);
        this.mesh = null;
        this.overlay = null;  // drawn over the mesh: the loops
        this.curves = null;   // and the feature curves
        new ResizeObserver(() => this.resize()).observe(canvas);
        this.resize();
        this.renderer.setAnimationLoop(() => {
            this.controls.update();
            this.renderer.render(this.scene, this.camera);
        });
    }

    resize() {
        const w = this.canvas.clientWidth || 300, h = this.canvas.clientHeight || 300;
        this.renderer.setSize(w, h, false);
        this.camera.aspect = w / h;
        this.camera.updateProjectionMatrix();
    }

    setOverlay(group, slot = 'overlay') {
        if (this[slot]) {
            this.scene.remove(this[slot]);
            this[slot].traverse((o) => o.geometry?.dispose());
        }
        this[slot] = group;
        if (group) this.scene.add(group);
    }

    show(geometry, material) {
        if (this.mesh) {
            this.scene.remove(this.mesh);
            this.mesh.geometry.dispose();
        }
        this.mesh = new THREE.Mesh(geometry, material);
        this.scene.add(this.mesh);
        geometry.computeBoundingSphere();
        const { center, radius } = geometry.boundingSphere;
        this.controls.target.copy(center);
        const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.1;
        this.camera.position.copy(center).add(new THREE.Vector3(0.55, 0.35, 0.75).normalize().multiplyScalar(distance));
        this.camera.near = distance / 100;
        this.camera.far = distance * 10;
        this.camera.updateProjectionMatrix();
    }
}

// Area-weighted smooth normals per vertex, then both expanded to one vertex per triangle corner
// (texture coordinates are per corner, so seams need no special case).
export function cornerArrays(positions, triangles) {
    const n = positions.length / 3;
    const normals = new Float64Array(3 * n);
    const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
    for (let f = 0; f < triangles.length; f += 3) {
        const [i, j, k] = [triangles[f], triangles[f + 1], triangles[f + 2]];
        a.fromArray(positions, 3 * i);
        b.fromArray(positions, 3 * j).sub(a);
        c.fromArray(positions, 3 * k).sub(a);
        b.cross(c);
        for (const v of [i, j, k]) {
            normals[3 * v] += b.x;
            normals[3 * v + 1] += b.y;
            normals[3 * v + 2] += b.z;
        }
    }
    const cornerPositions = new Float32Array(3 * triangles.length);
    const cornerNormals = new Float32Array(3 * triangles.length);
    for (let c2 = 0; c2 < triangles.length; ++c2) {
        const v = triangles[c2];
        const l = Math.hypot(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]) || 1;
        for (let k = 0; k < 3; ++k) {
            cornerPositions[3 * c2 + k] = positions[3 * v + k];
            cornerNormals[3 * c2 + k] = normals[3 * v + k] / l;
        }
    }
    return { cornerPositions, cornerNormals };
}

export function buildGeometry(data, positions = data.positions) {
    const geometry = new THREE.BufferGeometry();
    const { cornerPositions, cornerNormals } = cornerArrays(positions, data.triangles);
    geometry.setAttribute('position', new THREE.BufferAttribute(cornerPositions, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(cornerNormals, 3));
    if (data.uvs) geometry.setAttribute('uv', new THREE.BufferAttribute(data.uvs, 2));
    return geometry;
}

export function boundingRadius(positions) {
    const box = new THREE.Box3().setFromArray(positions);
    return box.getSize(new THREE.Vector3()).length() / 2;
}

// An unshaded tube through points (THREE.Vector3, at least 3; closed: back to the first) in the
// sRGB colour [r, g, b] (0..255): MeshBasicMaterial, so a test can find its exact colour.
export function tubeMesh(points, closed, radius, [r, g, b]) {
    const curve = new THREE.CatmullRomCurve3(points, closed, 'centripetal');
    const geometry = new THREE.TubeGeometry(curve, Math.max(64, 2 * points.length), radius, 6, closed);
    const colour = new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace);
    return new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: colour }));
}

// The RGBA pixels of a WebGL canvas, copied through a 2D canvas (WebGL's own buffer is not
// readable after compositing).
export function canvasPixels(canvas) {
    const probe = document.createElement('canvas');
    probe.width = canvas.width;
    probe.height = canvas.height;
    const ctx = probe.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    return ctx.getImageData(0, 0, probe.width, probe.height).data;
}

// Views clear to white: pixel i (RGBA index) of canvasPixels' data is background when all its
// channels are above 250.
export const isBackground = (data, i) => data[i] > 250 && data[i + 1] > 250 && data[i + 2] > 250;

// The box of a canvas's pixels that are not background, in canvas pixels ({ x0, y0, x1, y1 },
// inclusive; null when nothing is drawn), with the pixels it was measured on and the factor from
// canvas to CSS pixels (tests click at what they find).
export function drawnBox(canvas) {
    const data = canvasPixels(canvas);
    const w = canvas.width, h = canvas.height;
    let x0 = w, y0 = h, x1 = -1, y1 = -1;
    for (let y = 0; y < h; ++y)
        for (let x = 0; x < w; ++x) {
            if (isBackground(data, 4 * (y * w + x))) continue;
            x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
        }
    return { box: x1 < 0 ? null : { x0, y0, x1, y1 }, data, scale: canvas.clientWidth / w };
}

// How many pixels of RGBA data are within `tolerance` of the sRGB colour [r, g, b] in every
// channel (the tests find unshaded curves by their exact colour).
export function colourCount(data, [r, g, b], tolerance = 3) {
    let n = 0;
    for (let i = 0; i < data.length; i += 4)
        if (Math.abs(data[i] - r) <= tolerance && Math.abs(data[i + 1] - g) <= tolerance && Math.abs(data[i + 2] - b) <= tolerance) ++n;
    return n;
}
