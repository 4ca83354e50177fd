// The replay page's player: the scene (three.js), the timeline and the
// overlays, from the data `lynxstack replay --html` packs into the page
// (app/replay_html.cc says how). World frame: z up, metres.
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('lynx-data').textContent);

  function decode(b64, Type) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  }
  // Per frame and body: x, y, z in 0.1 mm, then qw, qx, qy, qz times 32767.
  const poses = decode(D.poses, Int16Array);
  const turntable = decode(D.turntable_angle, Float32Array);
  // Per frame and team (red, blue): omega, omega_std, grasp x, y, z (NaN: none).
  const belief = decode(D.belief, Float32Array);
  const nBodies = D.bodies.length, nFrames = D.frames;

  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x30343c);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
  camera.up.set(0, 0, 1);
  camera.position.set(0.95, -0.75, 0.75);
  camera.lookAt(0, 0, 0.08);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.75);
  sun.position.set(0.5, -1.0, 2.0);
  scene.add(sun);

  const lambert = (c) => new THREE.MeshLambertMaterial({ color: c });
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(2.0, 2.0), lambert(0x555a62));
  scene.add(floor);

  // The turntable, with a stripe so that its turning shows.
  const tt = D.turntable;
  const table = new THREE.Group();
  const disc = new THREE.Mesh(new THREE.CylinderGeometry(tt.radius, tt.radius, tt.top_z, 48), lambert(0x8a8f99));
  disc.rotation.x = Math.PI / 2;
  disc.position.z = tt.top_z / 2;
  table.add(disc);
  const stripe = new THREE.Mesh(new THREE.BoxGeometry(tt.radius, 0.006, 0.001), lambert(0x2b2f36));
  stripe.position.set(tt.radius / 2, 0, tt.top_z + 0.0006);
  table.add(stripe);
  table.position.set(tt.center[0], tt.center[1], 0);
  scene.add(table);

  for (const p of D.platforms) {
    const colour = p.kind === 'goal' ? 0x6f8f6a : 0x9a8a6a;
    const m = new THREE.Mesh(new THREE.BoxGeometry(p.size[0], p.size[1], p.size[2]), lambert(colour));
    m.position.set(p.top_center[0], p.top_center[1], p.top_center[2] - p.size[2] / 2);
    scene.add(m);
  }

  // Blocks: their white face is the local +z face (BoxGeometry's face 4).
  const teamColour = { red: 0xc83a32, blue: 0x3a62c8 };
  const meshes = D.bodies.map((b) => {
    const h = b.box_half_extents;
    const geometry = new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
    let material;
    if (b.name.startsWith('cube_')) {
      const side = lambert(b.name.startsWith('cube_dynamic') ? 0xe08a2c : 0x7b8fa8);
      material = [side, side, side, side, lambert(0xffffff), side];
    } else {
      const team = b.name.split('/')[0];
      const base = b.name.endsWith('/base');
      material = lambert(base ? 0x222222 : teamColour[team] || 0x999999);
    }
    const m = new THREE.Mesh(geometry, material);
    m.matrixAutoUpdate = true;
    scene.add(m);
    return m;
  });

  // Overlays: each team's planned grasp point.
  const graspMarks = ['red', 'blue'].map((team) => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.006, 16, 12),
                             new THREE.MeshBasicMaterial({ color: team === 'red' ? 0xffd23f : 0x3fffd2 }));
    m.visible = false;
    scene.add(m);
    return m;
  });

  const panel = document.getElementById('panel');
  const clock = document.getElementById('clock');
  const status = document.getElementById('status');
  const scrub = document.getElementById('scrub');
  scrub.max = String(nFrames - 1);

  // Events on the timeline, by kind.
  const kindColour = { grasp: '#56c26a', release: '#9aa0a6', placement: '#ffd23f', drop: '#ff4d4d',
                       arm_contact: '#ff9f1a', out_of_play: '#c77dff', knock: '#ff66cc',
                       final: '#ffffff' };
  const legend = document.querySelector('.legend');
  for (const k of Object.keys(kindColour)) {
    legend.insertAdjacentHTML('beforeend', '<span style="background:' + kindColour[k] + '"></span>' + k.replace(/_/g, ' '));
  }
  const marks = document.getElementById('marks');
  for (const e of D.events) {
    const div = document.createElement('div');
    div.className = 'mark';
    div.style.left = (100 * e.t / D.duration_s) + '%';
    div.style.background = kindColour[e.kind] || '#ffffff';
    div.title = e.t.toFixed(2) + ' s  ' + e.kind + (e.arm ? ' ' + e.arm : '') + (e.block ? ' ' + e.block : '');
    div.addEventListener('click', () => show(frameAt(e.t)));
    marks.appendChild(div);
  }

  function frameAt(t) {
    return Math.max(0, Math.min(nFrames - 1, Math.round(t / D.frame_dt_s)));
  }

  function trueRate(f) {
    const a = Math.max(0, f - 1), b = Math.min(nFrames - 1, f + 1);
    return b > a ? (turntable[b] - turntable[a]) / ((b - a) * D.frame_dt_s) : NaN;
  }

  let frame = 0;
  function show(f) {
    frame = f;
    scrub.value = String(f);
    const q = new THREE.Quaternion();
    for (let i = 0; i < nBodies; ++i) {
      const o = (f * nBodies + i) * 7;
      meshes[i].position.set(poses[o] * 1e-4, poses[o + 1] * 1e-4, poses[o + 2] * 1e-4);
      q.set(poses[o + 4] / 32767, poses[o + 5] / 32767, poses[o + 6] / 32767, poses[o + 3] / 32767).normalize();
      meshes[i].quaternion.copy(q);
    }
    table.rotation.z = turntable[f];
    const t = f * D.frame_dt_s;
    const lines = ['t ' + t.toFixed(2) + ' s of ' + D.duration_s.toFixed(0) + '   seed ' + D.seed + ', ' + D.sensing + ' sensing',
                   'turntable ' + trueRate(f).toFixed(3) + ' rad/s (true)'];
    ['red', 'blue'].forEach((team, k) => {
      const o = (f * 2 + k) * 5;
      const omega = belief[o], std = belief[o + 1];
      const name = team + ' (' + D.policies[team] + ')';
      if (!Number.isNaN(omega)) {
        lines.push(name + ': rate ' + omega.toFixed(3) + (Number.isFinite(std) ? ' +/- ' + std.toFixed(3) : ' (no tracked block)') + ' rad/s');
      } else {
        lines.push(name + ': no rate estimate');
      }
      const mark = graspMarks[k];
      mark.visible = !Number.isNaN(belief[o + 2]);
      if (mark.visible) mark.position.set(belief[o + 2], belief[o + 3], belief[o + 4]);
    });
    let latest = null;
    for (const e of D.events) if (e.t <= t + 1e-9) latest = e;
    if (latest) lines.push('last event: ' + latest.t.toFixed(2) + ' s ' + latest.kind + (latest.arm ? ' ' + latest.arm : '') + (latest.block ? ' ' + latest.block : ''));
    if (D.final && t >= D.final.t - D.frame_dt_s) lines.push('final: red ' + D.final.red_score + ', blue ' + D.final.blue_score + ', winner ' + D.final.winner);
    panel.textContent = lines.join('\n');
    clock.textContent = t.toFixed(2) + ' s';
    status.textContent = 'frame ' + f + ' of ' + nFrames + '; t = ' + t.toFixed(2) + ' s';
    renderer.render(scene, camera);
  }

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    show(frame);
  }

  let playing = false, last = 0, clockS = 0;
  const play = document.getElementById('play'), speed = document.getElementById('speed');
  function tick(now) {
    if (!playing) return;
    if (last) clockS += (now - last) / 1000 * Number(speed.value);
    last = now;
    const f = frameAt(clockS);
    if (f !== frame) show(f);
    if (f >= nFrames - 1) { playing = false; play.textContent = 'play'; return; }
    requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    if (playing) { clockS = frame * D.frame_dt_s; last = 0; requestAnimationFrame(tick); }
  });
  scrub.addEventListener('input', () => { playing = false; play.textContent = 'play'; show(Number(scrub.value)); });

  // file:///...page.html#t=12.5 opens at 12.5 s (the same path as the scrubber).
  function fromHash() {
    const m = /t=([0-9.]+)/.exec(location.hash);
    if (m) { scrub.value = String(frameAt(Number(m[1]))); scrub.dispatchEvent(new Event('input')); }
  }
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', fromHash);
  resize();
  fromHash();
  document.body.dataset.ready = '1';
})();
