// Injected at the top of a copy of the report by tests/report_browser.rs. It records what a
// reader would see go wrong: console errors, uncaught exceptions, resources that do not load,
// images that do not decode, and anything wider than the window. On the load event it writes
// the record into the page as JSON, in a pre element halfcar-browser-check, which
// `chromium --dump-dom` prints.
(function () {
  var found = { errors: [], images: [], overflow: [] };
  var consoleError = console.error;
  console.error = function () {
    found.errors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    consoleError.apply(console, arguments);
  };
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && t.tagName) {
      found.errors.push('cannot load a ' + t.tagName.toLowerCase());
    } else {
      found.errors.push('uncaught: ' + e.message);
    }
  }, true);
  window.addEventListener('unhandledrejection', function (e) {
    found.errors.push('unhandled rejection: ' + e.reason);
  });
  document.addEventListener('securitypolicyviolation', function (e) {
    found.errors.push('content security policy: ' + e.violatedDirective);
  });
  function overflow() {
    var w = document.documentElement.clientWidth;
    var page = document.documentElement.scrollWidth;
    if (page > w) found.overflow.push('page ' + page + ' px wide in a ' + w + ' px window');
    Array.prototype.forEach.call(document.body.querySelectorAll('*'), function (el) {
      var r = el.getBoundingClientRect();
      if (r.right > w + 0.5) {
        found.overflow.push(el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') +
          ' reaches ' + Math.round(r.right) + ' px');
      }
    });
    return w;
  }
  // Decodes an image by drawing it: a PNG that does not decode draws nothing (or throws),
  // and a figure (RGB, opaque) that decodes leaves no transparent pixel. Synchronous, so the
  // record is in the page before --dump-dom prints it (img.decode() resolves on another
  // thread, after the dump).
  function decodes(img) {
    if (!img.complete || !(img.naturalWidth > 0)) return 'not loaded';
    var canvas = document.createElement('canvas');
    canvas.width = img.naturalWidth;
    canvas.height = img.naturalHeight;
    var ctx = canvas.getContext('2d');
    try {
      ctx.drawImage(img, 0, 0);
    } catch (err) {
      return String(err);
    }
    var data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    var clear = 0;
    for (var k = 3; k < data.length; k += 4) if (data[k] !== 255) clear++;
    return clear ? clear + ' of ' + data.length / 4 + ' pixels not drawn' : '';
  }
  window.addEventListener('load', function () {
    var images = Array.prototype.slice.call(document.images);
    images.forEach(function (img, i) {
      var fault = decodes(img);
      if (fault) found.images.push('image ' + i + ' (' + img.alt + '): ' + fault);
    });
    var width = overflow();
    var pre = document.createElement('pre');
    pre.id = 'halfcar-browser-check';
    pre.textContent = JSON.stringify({ images: images.length, width: width, found: found });
    document.body.appendChild(pre);
  });
})();
