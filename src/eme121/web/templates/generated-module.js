// @HEADER@
// A classic script (it runs from file://, where a browser refuses ES modules) that is also a
// CommonJS module (Node's test runner requires it). Written from this template by
// eme121.web.generated: the @NAME@ markers are replaced there, each by JSON or by the printed
// functions; this template is the only hand-written JavaScript of a generated module.
(function (root, factory) {
  const value = factory();
  const collection = /*@COLLECTION@*/null, name = /*@NAME@*/null;
  if (typeof module === "object" && module.exports) module.exports = value;
  else if (collection) (root[collection] = root[collection] || {})[value.id] = value;
  else root[name] = value;
})(typeof self !== "undefined" ? self : this, function () {
"use strict";
/*@FUNCTIONS@*/
return Object.assign(/*@TABLE@*/{}, /*@EXPORTS@*/{});
});
