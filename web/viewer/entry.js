// The viewer page's behaviour, bundled with three.js into one classic script (build.sh) that
// smplicit_fit/avatar/viewer.py inlines into viewer.html: from file:// Chromium runs no ES modules and fetches
// no separate .glb, so the page carries everything and fetches nothing.
//
// The page (viewer.py) holds the markup: #viewer-canvas, #viewer-garments, #viewer-play, #viewer-message, and
// the avatar as base64 in <script id="viewer-glb" type="application/octet-stream">.
// For tests and the curious, the page exposes:
//   window.viewerReady = true         once the avatar has been drawn (after the first rendered frame)
//   window.viewerError = "<message>"  when anything fails (no WebGL, a loader error, an exception)
//   window.viewerNodes                glTF node name -> three.js Object3D, one per node with a mesh
//   window.viewerAction               the looping AnimationAction of the first clip, or null
import {
  AnimationMixer,
  Box3,
  Color,
  DirectionalLight,
  HemisphereLight,
  LinearSRGBColorSpace,
  PerspectiveCamera,
  Scene,
  Timer,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const BACKGROUND = 0xf2f3f5;
// The classes' order in the garment list, inside out; other node names follow in file order.
const CLASS_ORDER = ['body', 'upper', 'pants', 'skirt', 'shoes', 'hair'];

function fail(error) {
  const message = error && error.message ? error.message : String(error);
  if (window.viewerError === undefined) window.viewerError = message;
  const box = document.getElementById('viewer-message');
  if (box) {
    box.textContent = 'Cannot show the avatar: ' + message;
    box.hidden = false;
  }
  console.error('viewer:', message);
}

window.addEventListener('error', (event) => fail(event.error || event.message));
window.addEventListener('unhandledrejection', (event) => fail(event.reason));

function glbBytes() {
  const text = document.getElementById('viewer-glb').textContent.trim();
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(text);
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

function parseGlb(bytes) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(bytes.buffer, '', resolve, reject);
  });
}

// One entry per glTF node that holds a mesh (a Mesh, a SkinnedMesh, or a Group of its primitives), named by the
// node's name as written in the file (three.js sanitises Object3D.name).
function meshNodes(gltf) {
  const nodes = [];
  gltf.scene.traverse((object) => {
    const association = gltf.parser.associations.get(object);
    if (!association || association.nodes === undefined) return;
    const nodeDef = gltf.parser.json.nodes[association.nodes];
    if (nodeDef.mesh === undefined) return;
    nodes.push({ name: nodeDef.name || 'node ' + association.nodes, object });
  });
  const rank = (name) => (CLASS_ORDER.includes(name) ? CLASS_ORDER.indexOf(name) : CLASS_ORDER.length);
  return nodes.sort((a, b) => rank(a.name) - rank(b.name));
}

// A swatch colour for the list: the first primitive's base colour times its mean vertex colour (COLOR_0, linear
// as glTF stores it), which is where the exporter puts a scan's colours; a texture, if any, is not sampled.
function swatchColour(object) {
  let colour = null;
  object.traverse((child) => {
    if (colour || !child.isMesh) return;
    const material = Array.isArray(child.material) ? child.material[0] : child.material;
    colour = material && material.color ? material.color.clone() : new Color(0xffffff);
    const vertexColours = child.geometry.attributes.color;
    if (material && material.vertexColors && vertexColours) {
      const step = Math.max(1, Math.floor(vertexColours.count / 1000));
      const sum = [0, 0, 0];
      let samples = 0;
      for (let i = 0; i < vertexColours.count; i += step, samples++) {
        sum[0] += vertexColours.getX(i);
        sum[1] += vertexColours.getY(i);
        sum[2] += vertexColours.getZ(i);
      }
      colour.multiply(new Color().setRGB(sum[0] / samples, sum[1] / samples, sum[2] / samples, LinearSRGBColorSpace));
    }
  });
  return colour ? '#' + colour.getHexString() : '#999999';
}

function buildGarmentList(nodes, requestRender) {
  const list = document.getElementById('viewer-garments');
  for (const { name, object } of nodes) {
    const item = document.createElement('li');
    const label = document.createElement('label');
    const checkbox = document.createElement('input');
    checkbox.type = 'checkbox';
    checkbox.checked = object.visible;
    checkbox.dataset.node = name;
    checkbox.addEventListener('change', () => {
      object.visible = checkbox.checked;
      requestRender();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = swatchColour(object);
    label.append(checkbox, swatch, document.createTextNode(name));
    item.append(label);
    list.append(item);
  }
}

// Places the camera in front of the avatar (it faces +Z) so that its bounding sphere fills the view.
function frame(camera, controls, object) {
  const box = new Box3().setFromObject(object);
  if (box.isEmpty()) throw new Error('the avatar has no geometry to show');
  const centre = box.getCenter(new Vector3());
  const radius = Math.max(box.getSize(new Vector3()).length() / 2, 1e-3);
  const halfHeight = camera.fov * Math.PI / 360;
  const halfFov = Math.min(halfHeight, Math.atan(Math.tan(halfHeight) * camera.aspect));
  const distance = 1.15 * radius / Math.sin(halfFov);
  camera.position.copy(centre).add(new Vector3(0, 0.15 * radius, distance));
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.minDistance = radius * 0.2;
  controls.maxDistance = distance * 10;
  controls.update();
  return radius;
}

async function start() {
  const canvas = document.getElementById('viewer-canvas');
  const renderer = new WebGLRenderer({ canvas, antialias: true });  // throws where there is no WebGL
  renderer.setPixelRatio(window.devicePixelRatio);
  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  const camera = new PerspectiveCamera(35, 1, 0.01, 100);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;

  const gltf = await parseGlb(glbBytes());
  const avatar = gltf.scene;
  // Skinned vertices move away from the bind-pose bounds that culling tests, so culling would drop them.
  avatar.traverse((object) => {
    if (object.isSkinnedMesh) object.frustumCulled = false;
  });
  scene.add(avatar);

  let renderWanted = true;
  const requestRender = () => { renderWanted = true; };
  const resize = () => {
    renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
    camera.aspect = canvas.clientWidth / Math.max(canvas.clientHeight, 1);
    camera.updateProjectionMatrix();
    requestRender();
  };
  resize();
  window.addEventListener('resize', resize);
  controls.addEventListener('change', requestRender);
  const radius = frame(camera, controls, avatar);

  scene.add(new HemisphereLight(0xffffff, 0x8a8f99, 2.0));
  const sun = new DirectionalLight(0xffffff, 2.2);
  sun.position.copy(controls.target).add(new Vector3(0.6, 1.0, 0.8).multiplyScalar(3 * radius));
  sun.target.position.copy(controls.target);
  scene.add(sun, sun.target);

  const nodes = meshNodes(gltf);
  window.viewerNodes = Object.fromEntries(nodes.map(({ name, object }) => [name, object]));
  buildGarmentList(nodes, requestRender);

  const mixer = new AnimationMixer(avatar);
  const clip = gltf.animations[0];
  const action = clip ? mixer.clipAction(clip).play() : null;  // loops (LoopRepeat) by default
  window.viewerAction = action;
  const play = document.getElementById('viewer-play');
  if (action) {
    const label = () => { play.textContent = (action.paused ? 'Play' : 'Pause') + ' ' + (clip.name || 'animation'); };
    play.disabled = false;
    play.addEventListener('click', () => {
      action.paused = !action.paused;
      label();
    });
    label();
  } else {
    play.textContent = 'No animation';
    play.disabled = true;
  }

  // Renders only when something changed (a drag, a checkbox, the clip playing), so an idle page costs nothing.
  const timer = new Timer();
  timer.connect(document);  // no jump in the clip after the tab was hidden
  const animate = (timestamp) => {
    try {
      timer.update(timestamp);
      const seconds = timer.getDelta();
      const moving = controls.update();
      if (action && !action.paused) {
        mixer.update(seconds);
        renderWanted = true;
      }
      if (moving || renderWanted) {
        renderer.render(scene, camera);
        renderWanted = false;
        window.viewerReady = true;
      }
      requestAnimationFrame(animate);
    } catch (error) {
      fail(error);
    }
  };
  animate();
}

start().catch(fail);
