/* hanimkit library: the index table (data in data/index.js, written by `hanimkit library`).
 * Sorting, filtering and paging happen here, on the whole array; only one page of rows (and so
 * of thumbnails) is in the document at a time, so 5,000 bodies stay quick. */
(function () {
  "use strict";
  var L = window.HK_LIBRARY;
  var PAGE = 100;
  var cols = L.columns, bodies = L.bodies;
  var $ = function (id) { return document.getElementById(id); };
  var state = { sort: null, dir: 1, page: 0, shown: [] };

  // Default columns: the body measurements that some body has.
  cols.forEach(function (c, i) {
    if (c.measure && bodies.some(function (b) { return b.v[i] !== null; })) state.shown.push(i);
  });

  // Lengths to 0.1 mm, counts whole, the rest to 4 digits (as the body pages).
  function fmt(v, c) {
    if (v === null || v === undefined) return "";
    if (/_mm$/.test(c.key) || Math.abs(v) >= 1000) return v.toFixed(1);
    return Number.isInteger(v) ? String(v) : v.toPrecision(4);
  }
  function label(i) { return cols[i].label + (cols[i].unit ? " (" + cols[i].unit + ")" : ""); }
  function option(sel, value, text) {
    var o = document.createElement("option");
    o.value = value;
    o.textContent = text;
    sel.appendChild(o);
  }

  function fillSelects() {
    var f = $("filter-col"), a = $("add-col");
    f.textContent = "";
    a.textContent = "";
    option(f, "", "(no filter)");
    option(a, "", "(choose)");
    cols.forEach(function (c, i) {
      option(f, String(i), label(i));
      if (state.shown.indexOf(i) < 0) option(a, String(i), label(i));
    });
  }

  function compare(a, b) {
    var s = state.sort, x, y;
    if (s === "id") { x = a.id; y = b.id; }
    else if (s === "status") { x = a.status; y = b.status; }
    else { x = a.v[s]; y = b.v[s]; }
    // Missing values sort last in both directions.
    if (x === null && y === null) return a.id < b.id ? -1 : a.id > b.id ? 1 : 0;
    if (x === null) return 1;
    if (y === null) return -1;
    var d = x < y ? -1 : x > y ? 1 : 0;
    if (!d) d = a.id < b.id ? -1 : a.id > b.id ? 1 : 0;
    return d * state.dir;
  }

  function selected() {
    var q = $("search").value.trim().toLowerCase();
    var st = $("status").value;
    var fc = $("filter-col").value;
    var lo = parseFloat($("filter-min").value), hi = parseFloat($("filter-max").value);
    var out = bodies.filter(function (b) {
      if (q && b.id.toLowerCase().indexOf(q) < 0) return false;
      if (st === "ok" && b.status !== "ok") return false;
      if (st === "!ok" && b.status === "ok") return false;
      if (fc !== "") {
        var v = b.v[+fc];
        if (v === null) return false;
        if (!isNaN(lo) && v < lo) return false;
        if (!isNaN(hi) && v > hi) return false;
      }
      return true;
    });
    if (state.sort !== null) out.sort(compare);
    return out;
  }

  function header() {
    var tr = document.createElement("tr");
    function th(key, text, num, removable) {
      var h = document.createElement("th");
      h.dataset.key = key;
      if (num) h.className = "num";
      var b = document.createElement("button");
      b.type = "button";
      b.className = "sort";
      b.title = "sort by " + text;
      b.textContent = text;
      b.addEventListener("click", function () {
        var k = key === "id" || key === "status" ? key : +key;
        if (state.sort === k) state.dir = -state.dir;
        else { state.sort = k; state.dir = 1; }
        state.page = 0;
        render();
      });
      h.appendChild(b);
      var k = key === "id" || key === "status" ? key : +key;
      if (state.sort === k) h.setAttribute("aria-sort", state.dir > 0 ? "ascending" : "descending");
      if (removable) {
        var x = document.createElement("button");
        x.type = "button";
        x.className = "drop";
        x.title = "remove this column";
        x.textContent = "×";
        x.addEventListener("click", function () {
          state.shown.splice(state.shown.indexOf(+key), 1);
          if (state.sort === +key) state.sort = null;
          fillSelects();
          render();
        });
        h.appendChild(x);
      }
      tr.appendChild(h);
    }
    var t = document.createElement("th");
    t.textContent = "preview";
    tr.appendChild(t);
    th("id", "id", false, false);
    th("status", "status", false, false);
    state.shown.forEach(function (i) { th(String(i), label(i), true, true); });
    var thead = $("bodies").tHead;
    thead.textContent = "";
    thead.appendChild(tr);
  }

  function row(b) {
    var tr = document.createElement("tr");
    tr.dataset.id = b.id;
    var td = document.createElement("td");
    td.className = "thumb";
    if (b.thumb) {
      var a = document.createElement("a");
      a.href = b.page;
      var img = document.createElement("img");
      img.loading = "lazy";
      img.decoding = "async";
      img.alt = "preview of " + b.id;
      img.src = b.thumb;
      a.appendChild(img);
      td.appendChild(a);
    }
    tr.appendChild(td);
    td = document.createElement("td");
    td.className = "id";
    var link = document.createElement("a");
    link.href = b.page;
    link.textContent = b.id;
    td.appendChild(link);
    if (b.view) {
      var v = document.createElement("a");
      v.className = "view";
      v.href = b.view;
      v.textContent = "3D viewer";
      v.title = "the animated humanoid of " + b.id;
      td.appendChild(document.createElement("br"));
      td.appendChild(v);
    }
    tr.appendChild(td);
    td = document.createElement("td");
    var s = document.createElement("span");
    s.className = "status " + (b.status === "ok" ? "ok" : "bad");
    s.textContent = b.status;
    td.appendChild(s);
    if (b.reason) {
      var r = document.createElement("div");
      r.className = "reason";
      r.textContent = b.reason;
      td.appendChild(r);
    }
    tr.appendChild(td);
    state.shown.forEach(function (i) {
      var c = document.createElement("td");
      c.className = "num";
      c.textContent = fmt(b.v[i], cols[i]);
      tr.appendChild(c);
    });
    return tr;
  }

  function render() {
    header();
    var sel = selected();
    var pages = Math.max(1, Math.ceil(sel.length / PAGE));
    if (state.page >= pages) state.page = pages - 1;
    var from = state.page * PAGE, to = Math.min(sel.length, from + PAGE);
    var tbody = $("bodies").tBodies[0];
    var frag = document.createDocumentFragment();
    for (var i = from; i < to; i++) frag.appendChild(row(sel[i]));
    tbody.textContent = "";
    tbody.appendChild(frag);
    $("range").textContent = sel.length
      ? "bodies " + (from + 1) + "–" + to + " of " + sel.length
      : "no body matches";
    $("prev").disabled = state.page === 0;
    $("next").disabled = state.page >= pages - 1;
    var ok = bodies.filter(function (b) { return b.status === "ok"; }).length;
    $("counts").textContent = bodies.length + " bodies: " + ok + " ok, " +
      (bodies.length - ok) + " not ok";
  }

  ["search", "status", "filter-col", "filter-min", "filter-max"].forEach(function (id) {
    $(id).addEventListener("input", function () { state.page = 0; render(); });
  });
  $("add-col").addEventListener("change", function (e) {
    if (e.target.value === "") return;
    state.shown.push(+e.target.value);
    fillSelects();
    render();
  });
  $("prev").addEventListener("click", function () { state.page--; render(); });
  $("next").addEventListener("click", function () { state.page++; render(); });
  fillSelects();
  render();
})();
