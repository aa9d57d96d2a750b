#include "frames_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace splinepace::cli {
namespace {

constexpr double kWidth = 640, kHeight = 520;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// An orthographic view: azimuth and elevation (radians) around the data's centre, scaled to fit.
struct View {
  Vec3 centre{}, right{}, up{};
  double scale = 1.0;
  std::pair<double, double> at(const Vec3& p) const {
    const Vec3 d = p - centre;
    return {kWidth / 2 + scale * dot(d, right), kHeight / 2 + 20 - scale * dot(d, up)};
  }
};

View view_of(const std::vector<Vec3>& points, double azimuth, double elevation) {
  View v;
  v.right = Vec3{{-std::sin(azimuth), std::cos(azimuth), 0.0}};
  v.up = Vec3{{-std::sin(elevation) * std::cos(azimuth), -std::sin(elevation) * std::sin(azimuth), std::cos(elevation)}};
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points)
    for (std::size_t c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  v.centre = (lo + hi) * 0.5;
  const double radius = std::max(norm(hi - lo) / 2, 1e-300);
  v.scale = 0.45 * std::min(kWidth, kHeight - 40) / radius;
  return v;
}

std::string polyline(const View& v, const std::vector<Vec3>& points) {
  std::string d;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto [x, y] = v.at(points[k]);
    d += (k ? " L" : "M") + num(x) + " " + num(y);
  }
  return d;
}

std::string json_array(const std::vector<Vec3>& points) {
  std::string out = "[";
  for (std::size_t k = 0; k < points.size(); ++k)
    out += (k ? "," : "") + std::string("[") + num(points[k][0]) + "," + num(points[k][1]) + "," + num(points[k][2]) + "]";
  return out + "]";
}

}  // namespace

std::string frames_plot_svg(const CubicSpline<3>& spline, const Plot3& plot, const std::string& title,
                            std::optional<double> animate_fps) {
  std::vector<Vec3> curve;
  for (std::size_t i = 0; i < spline.path_segment_count(); ++i) {
    const Segment<3>& seg = spline.segments()[i];
    for (int j = 0; j < 24; ++j) curve.push_back(seg.position(seg.h * j / 24.0));
  }
  curve.push_back(spline.path_end_point());
  std::vector<Vec3> data(spline.points().begin(), spline.points().end()), at, tangent, up, side;
  for (const Sample<3>& s : plot.samples) at.push_back(s.point);
  const double azimuth = 0.6, elevation = 0.45;
  const View v = view_of(curve, azimuth, elevation);
  // Axes at about 24 evenly spaced samples, 6 % of the view's extent long.
  const double axis = 0.06 * std::min(kWidth, kHeight) / v.scale;
  const std::size_t every = std::max<std::size_t>(1, plot.frames.size() / 24);
  std::string axes;
  for (std::size_t k = 0; k < plot.frames.size(); ++k) {
    tangent.push_back(plot.frames[k].tangent);
    up.push_back(plot.frames[k].up);
    side.push_back(plot.frames[k].side);
    if (k % every != 0 && k + 1 != plot.frames.size()) continue;
    const Frame& f = plot.frames[k];
    const auto [x0, y0] = v.at(at[k]);
    for (const auto& [dir, color] : {std::pair{f.tangent, "#d62728"}, {f.up, "#2ca02c"}, {f.side, "#1f77b4"}}) {
      const auto [x1, y1] = v.at(at[k] + dir * axis);
      axes += "<line class=\"axis\" x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
              "\" stroke=\"" + color + "\" stroke-width=\"1.6\"/>\n";
    }
  }
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" + num(kHeight) +
                    "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) + "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  svg += "<text x=\"12\" y=\"22\" font-size=\"14\">" + title + "</text>\n";
  svg += "<text x=\"12\" y=\"" + num(kHeight - 10) + "\" font-size=\"11\" fill=\"#555555\">orthographic view" +
         std::string(animate_fps ? ", drag to turn" : "") +
         (plot.frames.empty() ? std::string() : "; tangent red, up green, side blue") + "</text>\n";
  svg += "<g id=\"scene\"><path id=\"curve\" d=\"" + polyline(v, curve) + "\" fill=\"none\" stroke=\"#8c8c8c\" stroke-width=\"1.4\"/>\n";
  for (const Vec3& p : data) {
    const auto [x, y] = v.at(p);
    svg += "<circle class=\"data\" cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"2.5\" fill=\"#000000\"/>\n";
  }
  for (const Vec3& p : at) {
    const auto [x, y] = v.at(p);
    svg += "<circle class=\"sample\" cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"1.6\" fill=\"#4a90c8\"/>\n";
  }
  svg += axes + "</g>\n";
  if (animate_fps && !at.empty()) {
    // The same drawing again from the data, for any view, and the moving object: its frame's
    // three axes, one sample per frame at the run's fps.
    svg += "<g id=\"mover\"></g>\n<script><![CDATA[\n";
    svg += "const curve=" + json_array(curve) + ",data=" + json_array(data) + ",at=" + json_array(at) +
           ",tan=" + json_array(tangent) + ",up=" + json_array(up) + ",side=" + json_array(side) + ";\n";
    svg += "const W=" + num(kWidth) + ",H=" + num(kHeight) + ",fps=" + num(*animate_fps) + ",axis=" + num(axis) +
           ",every=" + std::to_string(every) + ";\n";
    svg += R"JS(let az=0.6,el=0.45,k=0;const NS="http://www.w3.org/2000/svg";
const lo=[0,1,2].map(c=>Math.min(...curve.map(p=>p[c]))),hi=[0,1,2].map(c=>Math.max(...curve.map(p=>p[c])));
const mid=lo.map((l,c)=>(l+hi[c])/2),rad=Math.max(Math.hypot(hi[0]-lo[0],hi[1]-lo[1],hi[2]-lo[2])/2,1e-300);
const sc=0.45*Math.min(W,H-40)/rad;
function P(p){const d=[p[0]-mid[0],p[1]-mid[1],p[2]-mid[2]];
const r=[-Math.sin(az),Math.cos(az),0],u=[-Math.sin(el)*Math.cos(az),-Math.sin(el)*Math.sin(az),Math.cos(el)];
return [W/2+sc*(d[0]*r[0]+d[1]*r[1]),H/2+20-sc*(d[0]*u[0]+d[1]*u[1]+d[2]*u[2])];}
function el_(n,a){const e=document.createElementNS(NS,n);for(const k in a)e.setAttribute(k,a[k]);return e;}
function line(g,p,d,c,w){const a=P(p),b=P([p[0]+axis*d[0],p[1]+axis*d[1],p[2]+axis*d[2]]);
g.appendChild(el_("line",{x1:a[0],y1:a[1],x2:b[0],y2:b[1],stroke:c,"stroke-width":w}));}
function draw(){const g=document.getElementById("scene");while(g.firstChild)g.removeChild(g.firstChild);
g.appendChild(el_("path",{d:curve.map((p,i)=>(i?"L":"M")+P(p).join(" ")).join(" "),fill:"none",stroke:"#8c8c8c","stroke-width":1.4}));
for(const p of data){const a=P(p);g.appendChild(el_("circle",{cx:a[0],cy:a[1],r:2.5,fill:"#000"}));}
for(const p of at){const a=P(p);g.appendChild(el_("circle",{cx:a[0],cy:a[1],r:1.6,fill:"#4a90c8"}));}
for(let i=0;i<tan.length;i++)if(i%every==0||i==tan.length-1){line(g,at[i],tan[i],"#d62728",1.6);line(g,at[i],up[i],"#2ca02c",1.6);line(g,at[i],side[i],"#1f77b4",1.6);}
move();}
function move(){const m=document.getElementById("mover");while(m.firstChild)m.removeChild(m.firstChild);
const a=P(at[k]);m.appendChild(el_("circle",{cx:a[0],cy:a[1],r:5,fill:"#d62728",stroke:"#000","stroke-width":0.6}));
if(tan.length){line(m,at[k],tan[k].map(x=>2*x),"#d62728",3);line(m,at[k],up[k].map(x=>2*x),"#2ca02c",3);line(m,at[k],side[k].map(x=>2*x),"#1f77b4",3);}}
let drag=null;const svg=document.documentElement;
svg.addEventListener("pointerdown",e=>{drag=[e.clientX,e.clientY,az,el];});
svg.addEventListener("pointerup",()=>{drag=null;});
svg.addEventListener("pointermove",e=>{if(!drag)return;az=drag[2]-(e.clientX-drag[0])*0.01;
el=Math.max(-1.5,Math.min(1.5,drag[3]+(e.clientY-drag[1])*0.01));draw();});
draw();setInterval(()=>{k=(k+1)%at.length;move();},1000/fps);
]]></script>
)JS";
  }
  return svg + "</svg>\n";
}

}  // namespace splinepace::cli
