// orca WebXR hand-tracking page: streams every XR frame's 25 hand joints, wrist and head poses to the host.
// Protocol v1, documented in orca/teleop/webxr.py.  Plain script (no modules) so it runs in any WebXR browser.
(function () {
  'use strict';

  var JOINTS = [
    'wrist',
    'thumb-metacarpal', 'thumb-phalanx-proximal', 'thumb-phalanx-distal', 'thumb-tip',
    'index-finger-metacarpal', 'index-finger-phalanx-proximal', 'index-finger-phalanx-intermediate',
    'index-finger-phalanx-distal', 'index-finger-tip',
    'middle-finger-metacarpal', 'middle-finger-phalanx-proximal', 'middle-finger-phalanx-intermediate',
    'middle-finger-phalanx-distal', 'middle-finger-tip',
    'ring-finger-metacarpal', 'ring-finger-phalanx-proximal', 'ring-finger-phalanx-intermediate',
    'ring-finger-phalanx-distal', 'ring-finger-tip',
    'pinky-finger-metacarpal', 'pinky-finger-phalanx-proximal', 'pinky-finger-phalanx-intermediate',
    'pinky-finger-phalanx-distal', 'pinky-finger-tip'
  ];
  var params = new URLSearchParams(location.search);
  var MAX_HZ = Number(params.get('rate')) || 120;      // send cap (the headset renders at 72-120 Hz)
  var TARGET_HZ = Number(params.get('fps')) || 90;     // preferred XR frame rate where the browser lets us pick
  var MAX_BUFFERED = 128 * 1024;                        // skip a frame rather than queue stale ones
  var RECONNECT_MS = 750;
  var TOKEN = encodeURIComponent(params.get('token') || '');  // the session token `orca quest` printed

  var state = {
    ws: null, session: null, space: null, gl: null, epoch: 0, seq: 0, lastSend: -1e9,
    sent: 0, skipped: 0, frames: 0, hands: '', hostFrames: 0, hostDropped: 0, xrMode: null
  };
  window.orcaState = state;  // for debugging in the browser console (and the headless tests)

  function $(id) { return document.getElementById(id); }

  function report(level, message) {
    try {
      fetch('/log?token=' + TOKEN, {
        method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ level: level, message: String(message).slice(0, 500) })
      }).catch(function () {});
    } catch (e) { /* nothing left to report with */ }
  }
  window.addEventListener('error', function (e) { report('error', e.message + ' (' + e.filename + ':' + e.lineno + ')'); });
  window.addEventListener('unhandledrejection', function (e) { report('error', 'unhandled rejection: ' + e.reason); });

  function text(id, value, cls) {
    var el = $(id);
    if (!el) return;
    el.textContent = value;
    el.className = cls || '';
  }

  function render() {
    var ws = state.ws;
    text('st-page', window.isSecureContext ? 'secure context' : 'NOT a secure context: open it as http://localhost:PORT (adb reverse) or https',
         window.isSecureContext ? 'good' : 'bad');
    text('st-link', ws && ws.readyState === WebSocket.OPEN ? 'connected' : 'reconnecting…',
         ws && ws.readyState === WebSocket.OPEN ? 'good' : 'bad');
    text('st-xr', state.session ? 'running (' + state.xrMode + ')' : (state.xrMode ? 'ready (' + state.xrMode + ')' : 'WebXR unavailable'),
         state.session ? 'good' : '');
    text('st-hands', state.hands || '–');
    text('st-sent', String(state.sent) + (state.skipped ? ' (' + state.skipped + ' skipped)' : ''));
    text('st-host', state.hostFrames + ' / ' + state.hostDropped);
  }

  function connect() {
    var ws = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws?token=' + TOKEN);
    state.ws = ws;
    ws.onopen = function () {
      send({ type: 'hello', v: 1, user_agent: navigator.userAgent, secure: window.isSecureContext, xr: !!navigator.xr });
      render();
    };
    ws.onmessage = function (ev) {
      var m;
      try { m = JSON.parse(ev.data); } catch (e) { report('warn', 'unreadable status from host'); return; }
      if (m.type === 'status') { state.hostFrames = m.frames; state.hostDropped = m.dropped; render(); }
    };
    ws.onclose = function () { state.ws = null; render(); setTimeout(connect, RECONNECT_MS); };
    ws.onerror = function () { /* onclose follows and reconnects */ };
  }

  function send(obj) {
    var ws = state.ws;
    if (!ws || ws.readyState !== WebSocket.OPEN) return false;
    if (ws.bufferedAmount > MAX_BUFFERED) { state.skipped++; return false; }
    ws.send(JSON.stringify(obj));
    state.sent++;
    return true;
  }

  function event(name) {
    send({ type: 'event', v: 1, event: name, session_epoch: state.epoch, client_wall_ms: Date.now() });
  }

  function round(v) { return Math.round(v * 1e5) / 1e5; }  // 10 µm: plenty, and half the bytes

  function matrix(m) { var out = new Array(16); for (var i = 0; i < 16; i++) out[i] = round(m[i]); return out; }

  function readHand(frame, hand) {
    var spaces = [];
    for (var i = 0; i < JOINTS.length; i++) {
      var s = hand.get(JOINTS[i]);
      if (!s) return null;
      spaces.push(s);
    }
    var joints = [], wrist = null;
    if (typeof frame.fillPoses === 'function') {
      var m = new Float32Array(16 * JOINTS.length);
      if (!frame.fillPoses(spaces, state.space, m)) return null;
      for (var j = 0; j < JOINTS.length; j++) {
        joints.push([round(m[16 * j + 12]), round(m[16 * j + 13]), round(m[16 * j + 14])]);
      }
      wrist = matrix(m.subarray(0, 16));
    } else {
      for (var k = 0; k < spaces.length; k++) {
        var pose = frame.getJointPose(spaces[k], state.space);
        if (!pose) return null;  // the whole hand, or nothing
        var p = pose.transform.position;
        joints.push([round(p.x), round(p.y), round(p.z)]);
        if (k === 0) wrist = matrix(pose.transform.matrix);
      }
    }
    return { wrist: wrist, joints: joints };
  }

  function onFrame(time, frame) {
    var session = frame.session;
    session.requestAnimationFrame(onFrame);
    var layer = session.renderState.baseLayer;
    if (layer && state.gl) {  // an empty (transparent in AR) frame keeps the compositor happy
      state.gl.bindFramebuffer(state.gl.FRAMEBUFFER, layer.framebuffer);
      state.gl.clearColor(0, 0, 0, 0);
      state.gl.clear(state.gl.COLOR_BUFFER_BIT);
    }
    state.frames++;
    if (time - state.lastSend < 1000 / MAX_HZ - 0.5) return;
    var hands = {}, names = [];
    var sources = session.inputSources;
    for (var i = 0; i < sources.length; i++) {
      var src = sources[i];
      if (!src.hand || (src.handedness !== 'left' && src.handedness !== 'right')) continue;
      var h = readHand(frame, src.hand);
      if (h) { hands[src.handedness] = h; names.push(src.handedness); }
    }
    var msg = {
      type: 'telemetry', v: 1, seq: state.seq++, session_epoch: state.epoch, timestamp_ms: time,
      client_wall_ms: Date.now(), hands: hands
    };
    var viewer = frame.getViewerPose(state.space);
    if (viewer) msg.head = matrix(viewer.transform.matrix);
    if (send(msg)) state.lastSend = time;
    state.hands = names.join(' + ');
    if (state.frames % 30 === 0) render();
  }

  async function referenceSpace(session) {
    try { return await session.requestReferenceSpace('local'); } catch (e) { return session.requestReferenceSpace('local-floor'); }
  }

  async function start() {
    if (state.session || !state.xrMode) return;
    var session = await navigator.xr.requestSession(state.xrMode, { optionalFeatures: ['local-floor', 'hand-tracking'] });
    state.session = session;
    state.epoch = (Math.random() * 0xffffffff) >>> 0;  // a new session: the host re-anchors on a new epoch
    state.seq = 0;
    var canvas = document.createElement('canvas');
    var gl = canvas.getContext('webgl2', { xrCompatible: true }) || canvas.getContext('webgl', { xrCompatible: true });
    if (gl && gl.makeXRCompatible) await gl.makeXRCompatible();
    state.gl = gl;
    if (gl) session.updateRenderState({ baseLayer: new XRWebGLLayer(session, gl) });
    state.space = await referenceSpace(session);
    if (state.space.addEventListener) state.space.addEventListener('reset', function () { event('recenter'); });
    if (session.updateTargetFrameRate && session.supportedFrameRates && session.supportedFrameRates.length) {
      var rates = Array.prototype.slice.call(session.supportedFrameRates);
      var want = rates.indexOf(TARGET_HZ) >= 0 ? TARGET_HZ : Math.max.apply(null, rates);
      session.updateTargetFrameRate(want).catch(function () {});
    }
    session.addEventListener('end', function () { event('session_end'); state.session = null; state.hands = ''; render(); });
    event('session_start');
    session.requestAnimationFrame(onFrame);
    render();
  }

  async function detect() {
    if (!navigator.xr) { state.xrMode = null; return; }
    var modes = ['immersive-ar', 'immersive-vr'];
    for (var i = 0; i < modes.length; i++) {
      try { if (await navigator.xr.isSessionSupported(modes[i])) { state.xrMode = modes[i]; return; } } catch (e) { /* next */ }
    }
  }

  window.orcaStart = start;
  async function init() {
    connect();
    await detect();
    var button = $('start');
    button.disabled = !state.xrMode;
    button.addEventListener('click', function () {
      start().catch(function (e) { report('error', 'could not start the XR session: ' + e); text('st-xr', String(e), 'bad'); });
    });
    render();
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', init); else init();
})();
