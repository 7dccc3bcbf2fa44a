#include "MetricsPlot.h"

#include "ViewImage.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>


namespace plush {

void writeMetricsPlot(const std::string& path, const std::string& title, const std::string& xName,
                      const std::string& yName, const std::vector<PlotLine>& lines, int width, int height) {
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(14);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xName);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yName);
  chart->SetShowLegend(lines.size() > 1);
  static const unsigned char colours[6][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                              {214, 39, 40},  {148, 103, 189}, {140, 86, 75}};
  for (std::size_t k = 0; k < lines.size(); ++k) {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(xName.c_str());
    y->SetName(lines[k].name.empty() ? yName.c_str() : lines[k].name.c_str());
    for (std::size_t i = 0; i < lines[k].x.size(); ++i) x->InsertNextValue(lines[k].x[i]), y->InsertNextValue(lines[k].y[i]);
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
    plot->SetInputData(table, 0, 1);
    const unsigned char* c = colours[k % 6];
    plot->SetColor(c[0], c[1], c[2], 255);
    plot->SetWidth(2.0);
  }
  writeWindowPng(view->GetRenderWindow(), path);
}

}  // namespace plush
